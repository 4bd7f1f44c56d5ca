package org.autoid.pose.adapter.reader.sim.llrp;

import org.autoid.pose.adapter.reader.sim.SimFault;

import java.io.ByteArrayOutputStream;
import java.util.Random;

/**
 * What a {@link SimFault} does to the bytes of one LLRP frame. Pure. The BRI faults keep their
 * names; for a binary protocol they mean:
 * <ul>
 * <li>{@code NON_ASCII} (corrupt): the header's version bits become 7 — a frame no LLRP 1.0.1 peer accepts;</li>
 * <li>{@code GARBAGE}: random bytes before the frame;</li>
 * <li>{@code LONG_LINE}: the length field says 2 GiB (an oversized length);</li>
 * <li>{@code HALF_LINE}: only the first half of the frame (truncated);</li>
 * <li>{@code MISSING_OK}: the length field says half the frame (too short; the rest is out of step);</li>
 * <li>{@code DROP_REPLY}, {@code SILENCE}, {@code DISCONNECT}: nothing.</li>
 * </ul>
 * {@code DELAY}, {@code ERROR_REPLY} and {@code EVENT_INSIDE_REPLY} act on messages, not bytes
 * ({@link LlrpSimConnection}); here they leave the frame alone.
 */
final class LlrpFaultRenderer {
    private LlrpFaultRenderer() {}

    static byte[] render(byte[] frame, SimFault fault, Random random) {
        if (fault == null) return frame;
        byte[] f = frame.clone();
        switch (fault) {
            case DROP_REPLY, SILENCE, DISCONNECT -> {
                return new byte[0];
            }
            case NON_ASCII -> {
                f[0] |= 0x1C;
                return f;
            }
            case GARBAGE -> {
                ByteArrayOutputStream out = new ByteArrayOutputStream();
                byte[] noise = new byte[8 + random.nextInt(24)];
                random.nextBytes(noise);
                noise[0] = (byte) 0xFF; // version 7: never the start of a frame
                out.writeBytes(noise);
                out.writeBytes(f);
                return out.toByteArray();
            }
            case LONG_LINE -> {
                f[2] = (byte) 0x7F;
                f[3] = (byte) 0xFF;
                f[4] = (byte) 0xFF;
                f[5] = (byte) 0xFF;
                return f;
            }
            case HALF_LINE -> {
                return java.util.Arrays.copyOf(f, Math.max(1, f.length / 2));
            }
            case MISSING_OK -> {
                int shortLength = Math.max(10, f.length / 2);
                f[2] = (byte) (shortLength >>> 24);
                f[3] = (byte) (shortLength >>> 16);
                f[4] = (byte) (shortLength >>> 8);
                f[5] = (byte) shortLength;
                return f;
            }
            default -> {
                return f;
            }
        }
    }
}
