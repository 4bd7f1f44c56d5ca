package org.autoid.pose.adapter.reader.sim.llrp;

import org.autoid.pose.adapter.reader.BriLink;
import org.autoid.pose.adapter.reader.llrp.LlrpFramer;
import org.autoid.pose.adapter.reader.llrp.LlrpProtocolException;
import org.autoid.pose.adapter.reader.sim.FaultPlan;
import org.autoid.pose.adapter.reader.sim.HostConnection;
import org.autoid.pose.adapter.reader.sim.SimFault;
import org.llrp.ltk.generated.LLRPMessageFactory;
import org.llrp.ltk.generated.enumerations.ConnectionAttemptStatusType;
import org.llrp.ltk.generated.enumerations.StatusCode;
import org.llrp.ltk.generated.messages.ERROR_MESSAGE;
import org.llrp.ltk.generated.parameters.ReaderEventNotificationData;
import org.llrp.ltk.generated.parameters.ReaderExceptionEvent;
import org.llrp.ltk.generated.parameters.UTCTimestamp;
import org.llrp.ltk.generated.messages.READER_EVENT_NOTIFICATION;
import org.llrp.ltk.types.LLRPMessage;
import org.llrp.ltk.types.UTF8String_UTF_8;
import org.llrp.ltk.types.UnsignedInteger;
import org.llrp.ltk.types.UnsignedLong_DATETIME;

import java.io.IOException;
import java.util.Random;
import java.util.concurrent.ConcurrentLinkedQueue;

/**
 * One host connected to the LLRP simulator over any {@link BriLink} (TCP socket, in-process
 * pipe): sends the connection event, frames and decodes requests (LTK), runs
 * them through its {@link LlrpSimSession}, ticks the session's inventory and keepalives, and
 * spoils outgoing messages as the shared {@link FaultPlan} says.
 */
public final class LlrpSimConnection extends HostConnection {
    private final LlrpSimulator sim;
    private final LlrpSimSession session;
    private final LlrpFramer framer = new LlrpFramer();
    private final Random random = new Random();
    private final ConcurrentLinkedQueue<byte[]> injected = new ConcurrentLinkedQueue<>();

    LlrpSimConnection(LlrpSimulator sim, BriLink link) {
        super(sim, link);
        this.sim = sim;
        this.session = new LlrpSimSession(sim.field(), sim.antennaCount(), sim.roundMs(), sim.identity());
    }

    /** Sends these bytes as they are, between two messages (for fuzzing the host's framing). */
    public void inject(byte[] bytes) {
        injected.add(bytes.clone());
    }

    /** The host sent CLOSE_CONNECTION (a clean close rather than a dropped socket). */
    public boolean closeRequested() {
        return session.closeRequested();
    }

    /** KEEPALIVE_ACKs received from the host. */
    public long keepaliveAcks() {
        return session.keepaliveAcks();
    }

    @Override
    protected void serve() throws IOException, InterruptedException {
        if (!sim.claim(this)) {
            log.info("LLRP simulator: refusing {}, another host is connected", link.describe());
            send(session.connectionEvent(ConnectionAttemptStatusType.Failed_A_Client_Initiated_Connection_Already_Exists,
                    sim.wallMicros()));
            return;
        }
        send(session.connectionEvent(ConnectionAttemptStatusType.Success, sim.wallMicros()));
        byte[] buffer = new byte[8192];
        try {
            while (running()) {
                int n = link.read(buffer);
                if (n < 0) break;
                if (n > 0) framer.feed(buffer, 0, n);
                for (byte[] frame; running() && (frame = framer.next()) != null; ) {
                    LLRPMessage request = decode(frame);
                    if (request == null) continue;
                    for (LLRPMessage r : session.handle(request, sim.nowMs())) send(r);
                    if (session.closeRequested()) {
                        hangUp();
                        break;
                    }
                }
                for (byte[] raw; running() && (raw = injected.poll()) != null; ) link.write(raw);
                if (running()) for (LLRPMessage m : session.tick(sim.nowMs(), sim.wallMicros())) send(m);
            }
        } catch (LlrpProtocolException e) {
            log.warn("LLRP simulator: closing {}: host sent {}", link.describe(), e.getMessage());
        }
    }

    /** An undecodable request gets an ERROR_MESSAGE and is skipped (its frame was whole). */
    private LLRPMessage decode(byte[] frame) throws IOException, InterruptedException {
        try {
            LLRPMessage m = LLRPMessageFactory.createLLRPMessage(frame);
            if (m != null) return m;
        } catch (Exception | StackOverflowError e) {
            log.info("LLRP simulator: undecodable request from {}: {}", link.describe(), e.getMessage());
        }
        ERROR_MESSAGE err = LlrpSimSession.error(StatusCode.M_UnsupportedMessage, "cannot decode message type " + LlrpFramer.type(frame));
        send(err);
        return null;
    }

    private void send(LLRPMessage m) throws IOException, InterruptedException {
        SimFault f = nextFault(m.getName()).orElse(null);
        if (f == SimFault.SILENCE || f == SimFault.DISCONNECT) return;
        if (f == SimFault.ERROR_REPLY) m = errorInstead(m);
        if (f == SimFault.EVENT_INSIDE_REPLY) link.write(encode(readerException("simulated reader exception event")));
        link.write(LlrpFaultRenderer.render(encode(m), f, random));
    }

    /** A response keeps its ID but says {@code R_DeviceError}; anything else becomes an ERROR_MESSAGE. */
    private static LLRPMessage errorInstead(LLRPMessage m) {
        ERROR_MESSAGE e = LlrpSimSession.error(StatusCode.R_DeviceError, "simulated device error instead of " + m.getName());
        if (m.getName().endsWith("_RESPONSE")) {
            try {
                var setter = m.getClass().getMethod("setLLRPStatus", org.llrp.ltk.generated.parameters.LLRPStatus.class);
                setter.invoke(m, LlrpSimSession.status(StatusCode.R_DeviceError, "simulated device error"));
                return m;
            } catch (ReflectiveOperationException ignored) {
                // not a status-carrying response
            }
        }
        e.setMessageID(m.getMessageID() == null ? new UnsignedInteger(0) : m.getMessageID());
        return e;
    }

    private LLRPMessage readerException(String text) {
        ReaderExceptionEvent ex = new ReaderExceptionEvent();
        ex.setMessage(new UTF8String_UTF_8(text));
        ReaderEventNotificationData d = new ReaderEventNotificationData();
        UTCTimestamp ts = new UTCTimestamp();
        ts.setMicroseconds(new UnsignedLong_DATETIME(sim.wallMicros()));
        d.setTimestamp(ts);
        d.setReaderExceptionEvent(ex);
        READER_EVENT_NOTIFICATION n = new READER_EVENT_NOTIFICATION();
        n.setReaderEventNotificationData(d);
        n.setMessageID(new UnsignedInteger(0));
        return n;
    }

    private static byte[] encode(LLRPMessage m) throws IOException {
        try {
            return m.encodeBinary();
        } catch (Exception e) {
            throw new IOException("simulator cannot encode " + m.getName() + ": " + e.getMessage(), e);
        }
    }

}
