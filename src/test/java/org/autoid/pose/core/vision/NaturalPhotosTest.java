package org.autoid.pose.core.vision;

import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;

import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Issue 12, point 4: never a marker where there is none — in photographs the renderer did not draw.
 * Fifteen public-domain/CC0 photographs and textures from scikit-image's data set
 * (src/test/resources/natural/SOURCES.md), at 640×480 and halved to 320×240, upright, turned a
 * quarter and with light and dark swapped (so a dark-on-light print is tried as well).
 */
class NaturalPhotosTest {

    @Test
    void noMarkerIsFoundInNaturalPhotographs() throws Exception {
        List<Path> photos = photos();
        assertThat(photos).hasSizeGreaterThanOrEqualTo(15);
        MarkerDetector det = new MarkerDetector();
        List<String> found = new ArrayList<>();
        int tried = 0;
        for (Path p : photos) {
            RgbU8 full = ImageFiles.read(p);
            for (RgbU8 size : List.of(full, halve(full)))
                for (RgbU8 view : List.of(size, quarterTurn(size), inverted(size))) {
                    tried++;
                    DetectionResult r = det.detect(view);
                    if (r.found()) found.add(p.getFileName() + " " + view.width + "x" + view.height + ": " + r.markers());
                }
        }
        System.out.printf("[natural photos] %d of %d views with a marker%n", found.size(), tried);
        assertThat(tried).isEqualTo(photos.size() * 6);
        assertThat(found).as("markers found in photographs without one").isEmpty();
    }

    static List<Path> photos() throws URISyntaxException, java.io.IOException {
        Path dir = Path.of(NaturalPhotosTest.class.getResource("/natural").toURI());
        try (Stream<Path> s = Files.list(dir)) {
            return s.filter(f -> f.toString().endsWith(".jpg")).sorted().toList();
        }
    }

    /** 2×2 box average: 640×480 → 320×240, as a cheaper webcam would see the same scene. */
    static RgbU8 halve(RgbU8 in) {
        RgbU8 out = new RgbU8(in.width / 2, in.height / 2);
        for (int y = 0; y < out.height; y++)
            for (int x = 0; x < out.width; x++) {
                int a = in.index(2 * x, 2 * y), b = a + in.stride, o = out.index(x, y);
                for (int c = 0; c < 3; c++)
                    out.data[o + c] = (byte) (((in.data[a + c] & 255) + (in.data[a + 3 + c] & 255)
                            + (in.data[b + c] & 255) + (in.data[b + 3 + c] & 255) + 2) >> 2);
            }
        return out;
    }

    static RgbU8 quarterTurn(RgbU8 in) {
        RgbU8 out = new RgbU8(in.height, in.width);
        for (int y = 0; y < in.height; y++)
            for (int x = 0; x < in.width; x++) {
                int i = in.index(x, y), o = out.index(in.height - 1 - y, x);
                out.data[o] = in.data[i]; out.data[o + 1] = in.data[i + 1]; out.data[o + 2] = in.data[i + 2];
            }
        return out;
    }

    static RgbU8 inverted(RgbU8 in) {
        RgbU8 out = new RgbU8(in.width, in.height);
        for (int y = 0; y < in.height; y++)
            for (int x = 0; x < 3 * in.width; x++) out.data[out.index(0, y) + x] = (byte) ~in.data[in.index(0, y) + x];
        return out;
    }
}
