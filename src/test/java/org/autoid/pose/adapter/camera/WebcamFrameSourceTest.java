package org.autoid.pose.adapter.camera;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/**
 * No camera here (and maybe no libv4l-0): asking for one must give a clear error, never an
 * Error escaping or a hang.
 */
class WebcamFrameSourceTest {
    @Test
    @Timeout(30)
    void withoutACameraTheAnswerIsAClearException() {
        List<String> cams;
        try {
            cams = WebcamFrameSource.listDevices();
        } catch (FrameSourceException e) {
            assertThat(e.kind()).isEqualTo(FrameSourceException.Kind.UNAVAILABLE);
            assertThat(e.getMessage()).containsAnyOf("libv4l", "no camera", "cannot list");
            cams = null;
        }
        if (cams != null && !cams.isEmpty()) return; // a machine with a camera: nothing more to check here
        assertThatThrownBy(() -> WebcamFrameSource.open(0, 320, 240)).isInstanceOfSatisfying(FrameSourceException.class,
                e -> assertThat(e.kind()).isEqualTo(FrameSourceException.Kind.UNAVAILABLE));
    }
}
