package org.autoid.pose.adapter.image;

import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import javax.imageio.ImageIO;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.zip.CRC32;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class ImageFilesTest {
    @TempDir Path dir;

    static RgbU8 sample() {
        return SceneRenderer.render(SceneSpec.builder().resting(Side.BACK, 0.01, 0.02, 33).noiseSigma(3).clutter(2, 1, 1).build()).image();
    }

    static double meanAbsDiff(RgbU8 a, RgbU8 b) {
        long s = 0;
        for (int i = 0; i < a.data.length; i++) s += Math.abs((a.data[i] & 0xFF) - (b.data[i] & 0xFF));
        return (double) s / a.data.length;
    }

    @Test
    void pngAndBmpRoundTripExactly() throws IOException {
        RgbU8 img = sample();
        for (String name : new String[] {"a.png", "b.bmp", "C.PNG"}) {
            Path f = dir.resolve(name);
            ImageFiles.write(img, f);
            RgbU8 back = ImageFiles.read(f);
            assertThat(back.width).isEqualTo(320);
            assertThat(back.height).isEqualTo(240);
            assertThat(back.data).as(name).isEqualTo(img.data);
        }
    }

    @Test
    void jpegRoundTripIsCloseAndDeterministic() throws IOException {
        RgbU8 img = sample();
        Path f = dir.resolve("a.jpg");
        ImageFiles.write(img, f, 90);
        RgbU8 back = ImageFiles.read(f);
        assertThat(back.data).isNotEqualTo(img.data);
        assertThat(meanAbsDiff(back, img)).isLessThan(4);
        RgbU8 q70 = Jpeg.roundTrip(img, 70);
        assertThat(q70.data).isEqualTo(Jpeg.roundTrip(img, 70).data);
        assertThat(meanAbsDiff(q70, img)).isBetween(0.1, 8.0);
        assertThat(meanAbsDiff(Jpeg.roundTrip(img, 20), img)).isGreaterThan(meanAbsDiff(q70, img));
    }

    @Test
    void renderWithJpegAppliesTheSpecsQuality() {
        SceneSpec s = SceneSuites.noisyJpeg(1, 4).get(0);
        RenderedScene plain = SceneRenderer.render(s), jpeg = RenderedScenes.renderWithJpeg(s);
        assertThat(jpeg.truth()).isNotNull().isEqualTo(plain.truth()).hasSameHashCodeAs(plain.truth());
        assertThat(jpeg.image().data).isNotEqualTo(plain.image().data);
        SceneSpec none = s.toBuilder().jpegQuality(0).build();
        assertThat(RenderedScenes.renderWithJpeg(none).image().data).isEqualTo(SceneRenderer.render(none).image().data);
    }

    @Test
    void greyPngsAreAcceptedWithTheirLevels() throws IOException {
        for (int type : new int[] {BufferedImage.TYPE_BYTE_GRAY, BufferedImage.TYPE_USHORT_GRAY}) {
            BufferedImage g = new BufferedImage(40, 30, type);
            var r = g.getRaster();
            int max = type == BufferedImage.TYPE_BYTE_GRAY ? 255 : 65535;
            for (int y = 0; y < 30; y++) for (int x = 0; x < 40; x++) r.setSample(x, y, 0, (x * 6) * max / 255);
            Path f = dir.resolve("g" + type + ".png");
            assertThat(ImageIO.write(g, "png", f.toFile())).isTrue();
            RgbU8 back = ImageFiles.read(f);
            for (int x = 0; x < 40; x++) {
                int i = back.index(x, 7);
                assertThat(back.data[i] & 0xFF).as("type %d x %d", type, x).isEqualTo(x * 6);
                assertThat(back.data[i + 1]).isEqualTo(back.data[i]);
                assertThat(back.data[i + 2]).isEqualTo(back.data[i]);
            }
        }
    }

    @Test
    void emptyFileIsAClearError() throws IOException {
        Path f = Files.write(dir.resolve("empty.png"), new byte[0]);
        assertThatThrownBy(() -> ImageFiles.read(f)).isInstanceOf(ImageReadException.class)
                .hasMessageContaining("empty.png").hasMessageContaining("empty");
    }

    @Test
    void missingFileIsAClearError() {
        assertThatThrownBy(() -> ImageFiles.read(dir.resolve("nope.png"))).isInstanceOf(ImageReadException.class)
                .hasMessageContaining("nope.png").hasMessageContaining("no such file");
    }

    @Test
    void garbageIsAnUnknownFormat() throws IOException {
        byte[] junk = new byte[5000];
        new java.util.Random(3).nextBytes(junk);
        junk[0] = 'X'; // not accidentally a BMP/PNG/JPEG/GIF signature
        Path f = Files.write(dir.resolve("junk.png"), junk);
        assertThatThrownBy(() -> ImageFiles.read(f)).isInstanceOf(ImageReadException.class)
                .hasMessageContaining("junk.png").hasMessageContaining("unknown or unsupported image format");
    }

    @Test
    void truncatedPngAndJpegAreClearErrors() throws IOException {
        RgbU8 img = sample();
        for (String name : new String[] {"t.png", "t.jpg"}) {
            Path full = dir.resolve("full-" + name);
            ImageFiles.write(img, full);
            byte[] all = Files.readAllBytes(full);
            Path f = Files.write(dir.resolve(name), Arrays.copyOf(all, all.length / 2));
            assertThatThrownBy(() -> ImageFiles.read(f)).as(name).isInstanceOf(ImageReadException.class)
                    .hasMessageContaining(name).hasMessageMatching("(?s).*(truncated|damaged|corrupt).*");
        }
    }

    @Test
    void hugeHeaderIsRefusedBeforeDecoding() throws IOException {
        // A PNG whose header claims 8000×8000 (64 megapixels), with no pixel data at all: refusal must come from the header.
        Path f = Files.write(dir.resolve("huge.png"), pngHeaderOnly(8000, 8000));
        assertThatThrownBy(() -> ImageFiles.read(f)).isInstanceOf(ImageReadException.class)
                .hasMessageContaining("huge.png").hasMessageContaining("8000x8000").hasMessageContaining("refused before decoding");
        // With a higher cap the same file gets as far as decoding, and fails there cleanly (no data).
        assertThatThrownBy(() -> ImageFiles.read(f, 100_000_000L)).isInstanceOf(ImageReadException.class)
                .hasMessageContaining("huge.png").hasMessageNotContaining("refused before decoding");
        // And a small real image is refused by a small cap.
        Path small = dir.resolve("s.png");
        ImageFiles.write(sample(), small);
        assertThatThrownBy(() -> ImageFiles.read(small, 1000)).isInstanceOf(ImageReadException.class).hasMessageContaining("320x240");
    }

    @Test
    void unknownExtensionOnWriteIsRejected() {
        assertThatThrownBy(() -> ImageFiles.write(sample(), dir.resolve("x.tif"))).isInstanceOf(IOException.class).hasMessageContaining("extension");
    }

    /** Signature, IHDR (8-bit greyscale) with a correct CRC, then IEND. */
    static byte[] pngHeaderOnly(int w, int h) throws IOException {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        DataOutputStream out = new DataOutputStream(bytes);
        out.write(new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'});
        ByteArrayOutputStream ihdr = new ByteArrayOutputStream();
        DataOutputStream d = new DataOutputStream(ihdr);
        d.writeInt(w); d.writeInt(h); d.writeByte(8); d.writeByte(0); d.writeByte(0); d.writeByte(0); d.writeByte(0);
        chunk(out, "IHDR", ihdr.toByteArray());
        chunk(out, "IEND", new byte[0]);
        return bytes.toByteArray();
    }

    static void chunk(DataOutputStream out, String type, byte[] data) throws IOException {
        out.writeInt(data.length);
        byte[] t = type.getBytes(java.nio.charset.StandardCharsets.US_ASCII);
        out.write(t);
        out.write(data);
        CRC32 crc = new CRC32();
        crc.update(t);
        crc.update(data);
        out.writeInt((int) crc.getValue());
    }
}
