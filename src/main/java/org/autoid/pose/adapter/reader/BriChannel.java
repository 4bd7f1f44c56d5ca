package org.autoid.pose.adapter.reader;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import java.util.function.Consumer;

/**
 * One command/reply exchange at a time over an open link: write the command with a bare LF,
 * collect lines until {@code OK>}, hand {@code EVT:} lines to the event sink wherever they
 * appear (between replies or inside one), and recover from broken replies by resynchronising.
 * Not thread-safe; {@link BriReader} serialises calls.
 */
final class BriChannel {
    private static final Logger log = LoggerFactory.getLogger(BriChannel.class);

    /** After a broken reply: how long the line must stay quiet before we send PING. */
    static final Duration QUIET = Duration.ofMillis(40);

    private final BriLink link;
    private final Duration replyTimeout;
    private final Consumer<BriLine.Event> events;
    private final BriLineFramer framer = new BriLineFramer();
    private final Deque<BriFrame> frames = new ArrayDeque<>();
    private final byte[] buffer = new byte[1024];

    BriChannel(BriLink link, Duration replyTimeout, Consumer<BriLine.Event> events) {
        this.link = link;
        this.replyTimeout = replyTimeout;
        this.events = events;
    }

    BriLink link() {
        return link;
    }

    /**
     * Sends one command and returns its reply.
     *
     * @throws BriErrorException the reader answered with an error code (the link is fine)
     * @throws BriProtocolException the reply was broken and discarded; {@code linkLost} when
     *         resynchronising failed too
     * @throws ReaderException with {@code linkLost} when the link failed
     */
    BriReply command(String command) throws ReaderException {
        validate(command);
        drainEvents();
        try {
            // LF only: with the TTY attribute on, CR and LF both end a command, so CRLF would run it twice.
            link.write((command + "\n").getBytes(StandardCharsets.US_ASCII));
        } catch (IOException e) {
            throw new ReaderException("cannot send '" + command + "' to " + link.describe() + ": " + e.getMessage(), true, e);
        }
        List<BriLine> lines = new ArrayList<>();
        String broken = null;
        long deadline = System.nanoTime() + replyTimeout.toNanos();
        // A peer flooding us with lines that never include OK> must not keep us here forever.
        long hardDeadline = deadline + replyTimeout.toNanos();
        while (true) {
            BriFrame frame = System.nanoTime() - hardDeadline > 0 ? null : nextFrame(deadline);
            if (frame == null) {
                String why = framer.hasPartialLine()
                        ? "half line '" + framer.partialPreview() + "' and no OK> within " + replyTimeout.toMillis() + " ms"
                        : "no OK> within " + replyTimeout.toMillis() + " ms (" + lines.size() + " lines received)";
                log.error("reply to '{}' from {} discarded: {}; resynchronising", command, link.describe(), why);
                framer.reset();
                boolean synced = resync();
                throw new BriProtocolException("reply to '" + command + "' discarded: " + why
                        + (synced ? "" : "; resynchronising failed"), !synced);
            }
            if (!frame.isLine()) {
                String why = frame.kind() == BriFrame.Kind.TOO_LONG
                        ? "line over " + BriLineFramer.MAX_LINE + " characters ('" + frame.text() + "...')"
                        : "non-ASCII bytes in line '" + frame.text() + "'";
                if (broken == null) broken = why;
                continue;
            }
            BriLine line = BriReplyParser.parse(frame.text());
            if (line instanceof BriLine.Event ev) {
                events.accept(ev);
            } else if (line instanceof BriLine.Prompt) {
                break;
            } else {
                lines.add(line);
            }
        }
        if (broken != null) {
            // We did reach OK>, so the stream is in step again; only this reply is lost.
            log.error("reply to '{}' from {} discarded: {}", command, link.describe(), broken);
            throw new BriProtocolException("reply to '" + command + "' discarded: " + broken, false);
        }
        BriReply reply = new BriReply(command, lines);
        if (reply.error().isPresent()) throw new BriErrorException(reply.error().get(), command);
        return reply;
    }

    /**
     * Gets back in step with the reader: wait until the line is quiet, send {@code PING}, and
     * read until its {@code OK>} (any stale reply lines before it are discarded).
     *
     * @return whether the reader answered
     */
    boolean resync() {
        // Two tries: a single lost reply (line noise on the PING or its OK>) should not cost the link.
        return resyncOnce() || resyncOnce();
    }

    private boolean resyncOnce() {
        try {
            drainUntilQuiet();
            framer.reset();
            frames.clear();
            link.write("PING\n".getBytes(StandardCharsets.US_ASCII));
            long deadline = System.nanoTime() + replyTimeout.toNanos();
            long hardDeadline = deadline + replyTimeout.toNanos();
            while (true) {
                BriFrame frame = System.nanoTime() - hardDeadline > 0 ? null : nextFrame(deadline);
                if (frame == null) {
                    log.warn("resynchronising {} failed: no OK> to PING within {} ms", link.describe(), replyTimeout.toMillis());
                    return false;
                }
                if (!frame.isLine()) continue;
                BriLine line = BriReplyParser.parse(frame.text());
                if (line instanceof BriLine.Event ev) events.accept(ev);
                else if (line instanceof BriLine.Prompt) break;
            }
            // A late reply could still be in flight; swallow it so it is not taken for the next one.
            drainUntilQuiet();
            log.info("resynchronised with {}", link.describe());
            return true;
        } catch (IOException e) {
            log.warn("resynchronising {} failed: {}", link.describe(), e.getMessage());
            return false;
        }
    }

    /** Dispatches {@code EVT:} lines that arrived between replies; drops anything else as stray. */
    void drainEvents() throws ReaderException {
        long hardDeadline = System.nanoTime() + replyTimeout.toNanos();
        while (System.nanoTime() - hardDeadline < 0) {
            BriFrame frame = nextFrame(System.nanoTime());
            if (frame == null) return;
            if (!frame.isLine()) {
                log.warn("discarded a bad line between replies from {}: {} '{}'", link.describe(), frame.kind(), frame.text());
                continue;
            }
            BriLine line = BriReplyParser.parse(frame.text());
            if (line instanceof BriLine.Event ev) events.accept(ev);
            else log.warn("discarded a stray line between replies from {}: '{}'", link.describe(), frame.text());
        }
    }

    /** Waits up to {@code duration} for asynchronous events (for event-report mode without polling). */
    void listen(Duration duration) throws ReaderException {
        long deadline = System.nanoTime() + duration.toNanos();
        while (System.nanoTime() - deadline < 0) {
            BriFrame frame = nextFrame(deadline);
            if (frame == null) return;
            if (frame.isLine() && BriReplyParser.parse(frame.text()) instanceof BriLine.Event ev) events.accept(ev);
        }
    }

    private void drainUntilQuiet() throws ReaderException {
        long hardDeadline = System.nanoTime() + replyTimeout.toNanos();
        long quietUntil = System.nanoTime() + QUIET.toNanos();
        while (System.nanoTime() < quietUntil && System.nanoTime() < hardDeadline) {
            int n = readLink();
            if (n > 0) quietUntil = System.nanoTime() + QUIET.toNanos();
        }
        frames.clear();
        framer.reset();
    }

    /**
     * The next frame, reading the link at least once and until {@code deadline}
     * (System.nanoTime); null when none arrived in time. A peer that streams bytes without
     * ever finishing a line still ends at the deadline.
     */
    private BriFrame nextFrame(long deadline) throws ReaderException {
        if (frames.isEmpty()) {
            do {
                readLink();
            } while (frames.isEmpty() && System.nanoTime() - deadline < 0);
        }
        return frames.poll();
    }

    private int readLink() throws ReaderException {
        int n;
        try {
            n = link.read(buffer);
        } catch (IOException e) {
            throw new ReaderException("link " + link.describe() + " failed: " + e.getMessage(), true, e);
        }
        if (n < 0) throw new ReaderException("link " + link.describe() + " closed by the reader", true);
        if (n > 0) framer.feed(buffer, 0, n, frames::add);
        return n;
    }

    static void validate(String command) {
        if (command.length() > BriLineFramer.MAX_LINE) {
            throw new IllegalArgumentException("BRI commands are at most " + BriLineFramer.MAX_LINE + " characters");
        }
        for (int i = 0; i < command.length(); i++) {
            char c = command.charAt(i);
            if (c < 0x20 || c > 0x7E) throw new IllegalArgumentException("BRI commands are one line of printable ASCII");
        }
    }
}
