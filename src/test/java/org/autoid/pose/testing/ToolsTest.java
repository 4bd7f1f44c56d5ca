package org.autoid.pose.testing;

import org.junit.jupiter.api.Test;
import org.opentest4j.TestAbortedException;

import static org.assertj.core.api.Assertions.assertThatCode;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class ToolsTest {
    @Test
    void aToolOnThePathPasses() {
        assertThatCode(() -> Tools.requireTool("sh")).doesNotThrowAnyException();
    }

    @Test
    void aMissingToolSkipsOrFailsUnderCi() {
        boolean ci = "true".equalsIgnoreCase(System.getenv("CI"));
        assertThatThrownBy(() -> Tools.requireTool("no-such-tool-5f3a"))
                .isInstanceOf(ci ? AssertionError.class : TestAbortedException.class)
                .hasMessageContaining("no-such-tool-5f3a");
    }
}
