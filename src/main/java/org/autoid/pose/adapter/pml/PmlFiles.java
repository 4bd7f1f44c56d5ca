package org.autoid.pose.adapter.pml;

import org.autoid.pose.core.autoid.ObjectInfo;

import java.nio.file.Path;

/** PML from a local file, for the batch command and tests. */
public final class PmlFiles {
    private PmlFiles() {}

    /**
     * Reads a PML file (the paper's form or PML Core 1.0) of at most {@link PmlClient#DEFAULT_MAX_BYTES}.
     *
     * @throws org.autoid.pose.core.autoid.pml.PmlException naming the file and the problem
     */
    public static ObjectInfo load(Path file) {
        String source = file.toString();
        return PmlParser.parse(PmlClient.readFile(file, source, PmlClient.DEFAULT_MAX_BYTES), source);
    }
}
