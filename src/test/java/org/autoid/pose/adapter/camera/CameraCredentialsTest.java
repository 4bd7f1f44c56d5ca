package org.autoid.pose.adapter.camera;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.net.URI;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Map;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class CameraCredentialsTest {
    @TempDir
    Path dir;

    @Test
    void userInfoThenFileThenEnvironment() throws Exception {
        Path f = dir.resolve("cam.cred");
        Files.writeString(f, "# camera\nfile-user:file pass:with colon\n");
        Files.setPosixFilePermissions(f, PosixFilePermissions.fromString("rw-------"));
        Map<String, String> env = Map.of(CameraCredentials.ENV_USER, "env-user", CameraCredentials.ENV_PASSWORD, "env-pass");
        URI withInfo = URI.create("http://admin:p%40ss@127.0.0.1:81/video");
        assertThat(CameraCredentials.resolve(withInfo, f, env)).isEqualTo(new CameraCredentials("admin", "p@ss"));
        URI plain = URI.create("http://127.0.0.1:81/video");
        assertThat(CameraCredentials.resolve(plain, f, env)).isEqualTo(new CameraCredentials("file-user", "file pass:with colon"));
        assertThat(CameraCredentials.resolve(plain, null, env)).isEqualTo(new CameraCredentials("env-user", "env-pass"));
        assertThat(CameraCredentials.resolve(plain, null, Map.of())).isNull();
        assertThat(CameraCredentials.withoutUserInfo(withInfo)).isEqualTo(plain);
    }

    @Test
    void twoLineFileAndThePasswordIsNeverShown() throws Exception {
        Path f = dir.resolve("two");
        Files.writeString(f, "operator\n  s3cret  \n");
        Files.setPosixFilePermissions(f, PosixFilePermissions.fromString("r--------"));
        CameraCredentials c = CameraCredentials.fromFile(f);
        assertThat(c).isEqualTo(new CameraCredentials("operator", "s3cret"));
        assertThat(c.toString()).contains("operator").doesNotContain("s3cret");
    }

    @Test
    void aFileOthersCanReadIsRefusedAndABadOneNamed() throws Exception {
        Path f = dir.resolve("open");
        Files.writeString(f, "u:p\n");
        Files.setPosixFilePermissions(f, PosixFilePermissions.fromString("rw-r--r--"));
        assertThatThrownBy(() -> CameraCredentials.fromFile(f)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining(f.toString()).hasMessageContaining("chmod 600").hasMessageNotContaining("u:p");
        Path g = dir.resolve("bad");
        Files.writeString(g, "justoneword\n");
        Files.setPosixFilePermissions(g, PosixFilePermissions.fromString("rw-------"));
        assertThatThrownBy(() -> CameraCredentials.fromFile(g)).hasMessageContaining("expected one line 'user:password'");
        assertThatThrownBy(() -> CameraCredentials.fromFile(dir.resolve("missing"))).hasMessageContaining("cannot read");
    }
}
