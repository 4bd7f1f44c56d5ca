package org.autoid.pose.adapter.reader.sim;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class TagScriptTest {
    @Test
    void fieldsAndDefaults(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("tags.txt");
        Files.writeString(f, "# comment\n3005fb63ac1f3681ec880468\n35000000A0000000000004D2 2 500 3000\n\n  3000 3 10 # short EPC\n");
        assertThat(TagScript.load(f)).containsExactly(
                new SimTag("3005FB63AC1F3681EC880468", 1, 0, SimTag.FOREVER),
                new SimTag("35000000A0000000000004D2", 2, 500, 3000),
                new SimTag("3000", 3, 10, SimTag.FOREVER));
    }

    @Test
    void errorsNameTheLine() {
        assertThatThrownBy(() -> TagScript.parse(List.of("3005", "30X5"), "tags.txt"))
                .hasMessageContaining("tags.txt:2");
        assertThatThrownBy(() -> TagScript.parse(List.of("3005 1 500 100"), "t")).hasMessageContaining("t:1");
        assertThatThrownBy(() -> TagScript.parse(List.of("3005 9"), "t")).hasMessageContaining("antenna");
        assertThatThrownBy(() -> TagScript.parse(List.of("3005 1 2 3 4"), "t")).hasMessageContaining("too many");
    }
}
