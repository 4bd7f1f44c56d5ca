package org.autoid.pose.adapter.camera;

import org.junit.jupiter.api.Test;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.EOFException;
import java.io.IOException;
import java.nio.charset.StandardCharsets;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** The lenient multipart reader on bodies as real servers bend them. */
class MultipartReaderTest {
    private static byte[] bytes(String s) {
        return s.getBytes(StandardCharsets.ISO_8859_1);
    }

    private static MultipartReader reader(String body, String declared) {
        return new MultipartReader(new ByteArrayInputStream(bytes(body)), declared);
    }

    private static String next(MultipartReader r) throws IOException {
        return new String(r.nextPart(), StandardCharsets.ISO_8859_1);
    }

    @Test
    void boundaryFoundInTheBodyWhenTheHeaderGivesNone() throws Exception {
        // ffmpeg -f mpjpeg -listen 1: Content-Type application/octet-stream, parts with Content-length.
        MultipartReader r = reader("--ffmpeg\r\nContent-type: image/jpeg\r\nContent-length: 5\r\n\r\nAB\r\nC\r\n"
                + "--ffmpeg\r\nContent-type: image/jpeg\r\nContent-length: 3\r\n\r\nXYZ\r\n", null);
        assertThat(next(r)).isEqualTo("AB\r\nC");
        assertThat(r.boundaryLine()).isEqualTo("--ffmpeg");
        assertThat(next(r)).isEqualTo("XYZ");
        assertThatThrownBy(r::nextPart).isInstanceOf(EOFException.class);
    }

    @Test
    void partsWithoutContentLengthEndAtTheBoundaryWithCrlfOrBareLf() throws Exception {
        MultipartReader r = reader("preamble line\r\n--b\r\nContent-Type: image/jpeg\r\n\r\none\r\n--b\r\n\r\ntw\no\n--b\nX-Other: 1\n\nthree\r\n--b--\r\n", "b");
        assertThat(next(r)).isEqualTo("one");
        assertThat(next(r)).isEqualTo("tw\no");
        assertThat(next(r)).isEqualTo("three");
        assertThatThrownBy(r::nextPart).isInstanceOf(EOFException.class).hasMessageContaining("closing boundary");
    }

    @Test
    void aDeclaredBoundaryWithItsDashesAndGarbageBetweenParts() throws Exception {
        // Some cameras declare boundary=--myboundary and write exactly that line.
        MultipartReader r = reader("--myboundary\r\nContent-Length: 2\r\n\r\nhi\r\n\r\njunk\r\n--myboundary\r\nContent-Length: 2\r\n\r\nho", "--myboundary");
        assertThat(next(r)).isEqualTo("hi");
        assertThat(next(r)).isEqualTo("ho");
    }

    @Test
    void aBodyThatIsNotMultipartSaysSo() {
        assertThatThrownBy(() -> reader("hello", "x").nextPart()).isInstanceOf(EOFException.class);
        StringBuilder lines = new StringBuilder();
        for (int i = 0; i < 70; i++) lines.append("<p>line ").append(i).append("</p>\n");
        assertThatThrownBy(() -> reader(lines.toString(), null).nextPart()).hasMessageContaining("no multipart boundary line");
        ByteArrayOutputStream jpeg = new ByteArrayOutputStream();
        jpeg.writeBytes(new byte[] {(byte) 0xFF, (byte) 0xD8, (byte) 0xFF, (byte) 0xE0, 0, 16});
        assertThatThrownBy(() -> new MultipartReader(new ByteArrayInputStream(jpeg.toByteArray()), null).nextPart())
                .hasMessageContaining("single JPEG image");
    }

    @Test
    void aCutPartIsAnEndOfStream() {
        MultipartReader r = reader("--b\r\nContent-Length: 100\r\n\r\nonly a few bytes", "b");
        assertThatThrownBy(r::nextPart).isInstanceOf(EOFException.class).hasMessageContaining("inside a part");
    }

    @Test
    void boundaryParameter() {
        assertThat(MultipartReader.boundaryOf("multipart/x-mixed-replace;boundary=ffmpeg")).isEqualTo("ffmpeg");
        assertThat(MultipartReader.boundaryOf("Multipart/X-Mixed-Replace; charset=x; boundary=\"a b\"")).isEqualTo("a b");
        assertThat(MultipartReader.boundaryOf("application/octet-stream")).isNull();
    }
}
