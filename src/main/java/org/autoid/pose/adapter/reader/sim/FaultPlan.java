package org.autoid.pose.adapter.reader.sim;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.Optional;

/**
 * Which replies the simulator spoils, shared by its connections; thread-safe so a test or
 * the GUI can change it while the simulator runs. One-shot faults ({@link #once}) apply to
 * the next replies in order; periodic ones ({@code every N}) count replies; a reply delay
 * applies to every reply.
 */
public final class FaultPlan {
    private final Deque<SimFault> once = new ArrayDeque<>();
    private int dropEvery, corruptEvery, disconnectAfter;
    private long delayMs = 500, replyDelayMs;
    private long replies;
    private volatile boolean silent;

    /** Spoils the next reply not already claimed by an earlier {@code once}. */
    public synchronized FaultPlan once(SimFault fault) {
        if (fault == SimFault.SILENCE) silent = true;
        else once.add(fault);
        return this;
    }

    /** Drops every n-th reply (0 = never). */
    public synchronized FaultPlan dropEvery(int n) {
        dropEvery = Math.max(0, n);
        return this;
    }

    /** Corrupts a byte of every n-th reply (0 = never). */
    public synchronized FaultPlan corruptEvery(int n) {
        corruptEvery = Math.max(0, n);
        return this;
    }

    /** Drops the connection instead of the n-th reply, once (0 = never). */
    public synchronized FaultPlan disconnectAfter(int n) {
        disconnectAfter = Math.max(0, n);
        return this;
    }

    /** Extra delay of a {@link SimFault#DELAY} reply. */
    public synchronized FaultPlan delayMs(long ms) {
        delayMs = Math.max(0, ms);
        return this;
    }

    public synchronized long delayMs() {
        return delayMs;
    }

    /** Delays every reply (a slow reader); 0 = none. */
    public synchronized FaultPlan replyDelayMs(long ms) {
        replyDelayMs = Math.max(0, ms);
        return this;
    }

    public synchronized long replyDelayMs() {
        return replyDelayMs;
    }

    public boolean silent() {
        return silent;
    }

    /** Back to a well-behaved reader. */
    public synchronized FaultPlan clear() {
        once.clear();
        dropEvery = corruptEvery = disconnectAfter = 0;
        replyDelayMs = 0;
        silent = false;
        return this;
    }

    /** The fault for the next reply, if any (called once per reply; public for the LLRP simulator). */
    public synchronized Optional<SimFault> next() {
        replies++;
        if (!once.isEmpty()) return Optional.of(once.poll());
        if (disconnectAfter > 0 && replies == disconnectAfter) return Optional.of(SimFault.DISCONNECT);
        if (dropEvery > 0 && replies % dropEvery == 0) return Optional.of(SimFault.DROP_REPLY);
        if (corruptEvery > 0 && replies % corruptEvery == 0) return Optional.of(SimFault.NON_ASCII);
        return Optional.empty();
    }
}
