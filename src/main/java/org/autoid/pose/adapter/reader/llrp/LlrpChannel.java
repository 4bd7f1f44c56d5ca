package org.autoid.pose.adapter.reader.llrp;

import org.autoid.pose.adapter.reader.BriLink;
import org.autoid.pose.adapter.reader.ReaderException;
import org.llrp.ltk.generated.LLRPMessageFactory;
import org.llrp.ltk.generated.messages.ERROR_MESSAGE;
import org.llrp.ltk.generated.messages.KEEPALIVE;
import org.llrp.ltk.generated.messages.KEEPALIVE_ACK;
import org.llrp.ltk.types.LLRPMessage;
import org.llrp.ltk.types.UnsignedInteger;

import java.io.IOException;
import java.time.Duration;
import java.util.function.Consumer;
import java.util.function.Predicate;

/**
 * One LLRP connection over a byte pipe: frames out (LTK's {@code encodeBinary}) and in
 * ({@link LlrpFramer}, then LTK's {@code LLRPMessageFactory}), message IDs, request/response
 * matching, {@code KEEPALIVE} answered at once with a {@code KEEPALIVE_ACK} of the same ID,
 * everything else handed to the asynchronous handler. Every wait has a deadline; a broken
 * frame, a frame left unfinished for {@code responseTimeout}, EOF or a link error throw with
 * {@code linkLost}. Not thread-safe: the reader serialises calls. Package-private.
 */
final class LlrpChannel {
    private final BriLink link;
    private final Duration responseTimeout;
    private final LlrpFramer framer;
    private final Consumer<LLRPMessage> asyncHandler;
    private final byte[] buffer = new byte[8192];
    private long nextId = 1;
    private long lastReceivedNanos = System.nanoTime();
    private long partialSinceNanos = -1;

    LlrpChannel(BriLink link, Duration responseTimeout, int maxFrame, Consumer<LLRPMessage> asyncHandler) {
        this.link = link;
        this.responseTimeout = responseTimeout;
        this.framer = new LlrpFramer(maxFrame);
        this.asyncHandler = asyncHandler;
    }

    BriLink link() {
        return link;
    }

    long lastReceivedNanos() {
        return lastReceivedNanos;
    }

    /** Sends a message with a fresh message ID; returns that ID. */
    long send(LLRPMessage m) throws ReaderException {
        long id = nextId++;
        m.setMessageID(new UnsignedInteger(id));
        write(m);
        return id;
    }

    private void write(LLRPMessage m) throws ReaderException {
        byte[] bytes;
        try {
            bytes = m.encodeBinary();
        } catch (Exception e) {
            throw new ReaderException("cannot encode " + m.getName() + ": " + e.getMessage(), false, e);
        }
        try {
            link.write(bytes);
        } catch (IOException e) {
            throw new ReaderException("cannot send " + m.getName() + " to " + link.describe() + ": " + e.getMessage(), true, e);
        }
    }

    /**
     * Sends {@code request} and waits for its response ({@code responseType} or an
     * {@code ERROR_MESSAGE}, same message ID); other messages meanwhile go to the handler.
     */
    <T extends LLRPMessage> LLRPMessage transact(LLRPMessage request, Class<T> responseType) throws ReaderException {
        return transact(request, responseType, responseTimeout);
    }

    <T extends LLRPMessage> LLRPMessage transact(LLRPMessage request, Class<T> responseType, Duration timeout)
            throws ReaderException {
        long id = send(request);
        return await(m -> (responseType.isInstance(m) || m instanceof ERROR_MESSAGE) && m.getMessageID() != null
                && m.getMessageID().toLong() == id, timeout, request.getName() + "'s response");
    }

    /** Waits for the first message that matches; others go to the handler. */
    LLRPMessage await(Predicate<LLRPMessage> wanted, Duration timeout, String what) throws ReaderException {
        long deadline = System.nanoTime() + timeout.toNanos();
        while (true) {
            LLRPMessage m = nextMessage(deadline);
            if (m == null) {
                throw new ReaderException("no " + what + " from " + link.describe() + " within " + timeout.toMillis() + " ms", false);
            }
            if (wanted.test(m)) return m;
            dispatch(m);
        }
    }

    /** Handles what has arrived, for at most {@code budget}; returns early once the link is quiet. */
    void drain(Duration budget) throws ReaderException {
        long deadline = System.nanoTime() + budget.toNanos();
        while (System.nanoTime() < deadline) {
            LLRPMessage m = nextMessage(0);
            if (m == null) {
                if (!framer.hasPartial()) return;
                if (pump() == 0) return;
                continue;
            }
            dispatch(m);
        }
    }

    private void dispatch(LLRPMessage m) throws ReaderException {
        if (m instanceof KEEPALIVE k) {
            KEEPALIVE_ACK ack = new KEEPALIVE_ACK();
            ack.setMessageID(k.getMessageID() == null ? new UnsignedInteger(0) : k.getMessageID());
            write(ack);
        }
        asyncHandler.accept(m);
    }

    /**
     * The next decoded message: a frame already buffered, else read until one is complete or
     * {@code deadlineNanos} passes (0 = one read at most). Null when none arrived.
     */
    private LLRPMessage nextMessage(long deadlineNanos) throws ReaderException {
        while (true) {
            byte[] frame = framer.next();
            if (frame != null) {
                partialSinceNanos = framer.hasPartial() ? System.nanoTime() : -1;
                return decode(frame);
            }
            checkPartial();
            if (deadlineNanos == 0) {
                if (pump() == 0) return null;
                frame = framer.next();
                if (frame == null) {
                    checkPartial();
                    return null;
                }
                partialSinceNanos = framer.hasPartial() ? System.nanoTime() : -1;
                return decode(frame);
            }
            if (System.nanoTime() >= deadlineNanos) return null;
            pump();
        }
    }

    /** An unfinished frame may wait for its bytes at most one response timeout. */
    private void checkPartial() throws LlrpProtocolException {
        if (!framer.hasPartial()) {
            partialSinceNanos = -1;
            return;
        }
        long now = System.nanoTime();
        if (partialSinceNanos < 0) partialSinceNanos = now;
        else if (now - partialSinceNanos > responseTimeout.toNanos()) {
            throw new LlrpProtocolException("truncated LLRP frame: " + framer.buffered() + " of "
                    + (framer.expected() == 0 ? "?" : framer.expected()) + " bytes arrived, then nothing for "
                    + responseTimeout.toMillis() + " ms");
        }
    }

    /** One read from the link (waits at most the link's poll interval); returns the bytes read. */
    private int pump() throws ReaderException {
        // poller.stop() interrupts a read that outlives its grace period: give the thread back
        if (Thread.currentThread().isInterrupted()) throw new ReaderException("interrupted while talking to " + link.describe(), true);
        int n;
        try {
            n = link.read(buffer);
        } catch (IOException e) {
            throw new ReaderException("link to " + link.describe() + " failed: " + e.getMessage(), true, e);
        }
        if (n < 0) throw new ReaderException("reader at " + link.describe() + " closed the connection", true);
        if (n > 0) {
            lastReceivedNanos = System.nanoTime();
            framer.feed(buffer, 0, n);
        }
        return n;
    }

    private static LLRPMessage decode(byte[] frame) throws LlrpProtocolException {
        LLRPMessage m;
        try {
            m = LLRPMessageFactory.createLLRPMessage(frame);
        } catch (Exception | StackOverflowError e) {
            // LTK throws InvalidLLRPMessageException, but also runtime exceptions on bad inner lengths
            throw new LlrpProtocolException("malformed LLRP frame: type " + LlrpFramer.type(frame) + ", "
                    + frame.length + " bytes, cannot be decoded (" + e.getClass().getSimpleName()
                    + (e.getMessage() == null ? "" : ": " + e.getMessage()) + ")", e);
        }
        if (m == null) {
            throw new LlrpProtocolException("malformed LLRP frame: unknown message type " + LlrpFramer.type(frame));
        }
        return m;
    }
}
