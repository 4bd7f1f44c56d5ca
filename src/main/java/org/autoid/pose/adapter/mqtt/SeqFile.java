package org.autoid.pose.adapter.mqtt;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;

/**
 * A station's message sequence numbers, strictly increasing and never reused across restarts:
 * the file holds the first number not yet handed out-or-reserved, and numbers are reserved a
 * block at a time (the file is rewritten atomically before the block is used). A crash skips
 * what was left of the block; it never hands out a number twice.
 */
public final class SeqFile {
    private final Path file;
    private final int block;
    private long next, limit;

    private SeqFile(Path file, int block, long start) {
        this.file = file;
        this.block = block;
        this.next = start;
        this.limit = start;
    }

    public static SeqFile open(Path file, int block) throws IOException {
        if (block < 1) throw new IllegalArgumentException("block must be >= 1");
        long start = 1;
        if (Files.exists(file)) {
            String s = Files.readString(file, StandardCharsets.US_ASCII).trim();
            try {
                start = Long.parseLong(s);
            } catch (NumberFormatException e) {
                throw new IOException("sequence file " + file + " does not hold a number ('" + s + "'); "
                        + "remove it only if no aggregator has this station's messages");
            }
        }
        SeqFile f = new SeqFile(file, block, start);
        f.reserve();
        return f;
    }

    /** The next number; reserves a new block first when this one is used up. */
    public synchronized long next() {
        if (next >= limit) {
            try {
                reserve();
            } catch (IOException e) {
                throw new UncheckedIOException("cannot save the sequence file " + file + ": " + e.getMessage(), e);
            }
        }
        return next++;
    }

    private void reserve() throws IOException {
        long newLimit = limit + block;
        Path dir = file.toAbsolutePath().getParent();
        if (dir != null) Files.createDirectories(dir);
        Path tmp = Files.createTempFile(dir, file.getFileName().toString(), ".tmp");
        Files.writeString(tmp, Long.toString(newLimit) + "\n", StandardCharsets.US_ASCII);
        try {
            Files.move(tmp, file, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
        } catch (AtomicMoveNotSupportedException e) {
            Files.move(tmp, file, StandardCopyOption.REPLACE_EXISTING);
        }
        limit = newLimit;
    }

    public Path file() {
        return file;
    }
}
