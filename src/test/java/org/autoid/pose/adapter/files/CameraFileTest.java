package org.autoid.pose.adapter.files;

import org.autoid.pose.core.geometry.CameraParams;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** The camera file of geometry.md read back as written, and every error naming the file and what was wrong. */
class CameraFileTest {
    @TempDir
    Path dir;

    @Test
    void whatIsWrittenIsReadBack() throws Exception {
        Path f = dir.resolve("camera.json");
        CameraParams p = CameraParams.paperRig().withSize(320, 240);
        CameraFile.write(p, f);
        assertThat(CameraFile.read(f)).isEqualTo(p);
    }

    @Test
    void fileErrorsNameTheFile() throws Exception {
        Path missing = dir.resolve("none.json");
        assertThatThrownBy(() -> CameraFile.read(missing)).isInstanceOf(IOException.class)
                .hasMessageStartingWith(missing + ": cannot read camera file (");
        Path broken = Files.writeString(dir.resolve("broken.json"), "{\"width\": ");
        assertThatThrownBy(() -> CameraFile.read(broken)).hasMessageStartingWith(broken + ": not valid JSON (");
        assertThatThrownBy(() -> CameraFile.parse("[640, 480]", "c.json")).hasMessage("c.json: camera file must be a JSON object");
        assertThatThrownBy(() -> CameraFile.parse("", "c.json")).hasMessage("c.json: camera file must be a JSON object");
    }

    @Test
    void keyErrorsAreListedTogether() {
        String json = "{\"width\": 640.5, \"height\": 480, \"height_m\": 1.0, \"fov_x_deg\": 60, \"fov_y_deg\": 45,"
                + " \"tilt_x_deg\": 0, \"tilt_y_deg\": 0, \"lens\": 0}";
        assertThatThrownBy(() -> CameraFile.parse(json, "c.json")).isInstanceOf(IOException.class)
                .hasMessageStartingWith("c.json: ").hasMessageContaining("unknown key 'lens'")
                .hasMessageContaining("missing key 'lens_k'").hasMessageContaining("'width' must be a whole number");
    }
}
