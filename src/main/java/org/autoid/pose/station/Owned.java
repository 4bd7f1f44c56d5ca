package org.autoid.pose.station;

import java.util.ArrayDeque;
import java.util.Deque;

/**
 * What a {@link StationBuilder} opened besides the station's source and reader (a simulated
 * station, a simulator behind an in-process reader, ...): closed in the reverse order of opening.
 */
public final class Owned implements AutoCloseable {
    private final Deque<AutoCloseable> items = new ArrayDeque<>();

    /** Takes {@code item} into ownership and returns it. */
    public synchronized <T extends AutoCloseable> T add(T item) {
        items.push(item);
        return item;
    }

    /** Closes everything, newest first; a failing close does not keep the others open. Idempotent. */
    @Override
    public void close() {
        while (true) {
            AutoCloseable c;
            synchronized (this) {
                c = items.poll();
            }
            if (c == null) return;
            try {
                c.close();
            } catch (Exception ignored) {
                // best effort: the rest still closes
            }
        }
    }
}
