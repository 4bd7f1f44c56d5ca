package org.autoid.pose.testing;

import org.junit.jupiter.api.Test;
import org.opentest4j.AssertionFailedError;
import org.opentest4j.TestAbortedException;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class ToolsTest {
    @Test
    void missingToolSkipsOrFailsUnderCi() {
        Class<? extends Throwable> expected = "true".equalsIgnoreCase(System.getenv("CI"))
                ? AssertionFailedError.class : TestAbortedException.class;
        assertThatThrownBy(() -> Tools.requireTool("no-such-tool-4f2a"))
                .isInstanceOf(expected).hasMessageContaining("'no-such-tool-4f2a' is not installed");
    }

    @Test
    void presentToolIsFound() {
        assertThat(Tools.find("sh")).isPresent();
        assertThat(Tools.freeUdpPort()).isBetween(1, 65535);
        assertThat(Tools.freeTcpPort()).isBetween(1, 65535);
    }
}
