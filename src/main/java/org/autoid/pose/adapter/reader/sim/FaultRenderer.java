package org.autoid.pose.adapter.reader.sim;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Random;

/**
 * Turns reply lines into the bytes the simulated reader sends: each line ends in CRLF (as BRI
 * replies do), optionally spoiled by a {@link SimFault}. Pure logic.
 */
final class FaultRenderer {
    private FaultRenderer() {}

    /** The wire bytes of a reply; {@code reply} ends with {@code OK>}. */
    static byte[] render(List<String> reply, SimFault fault, Random random, String eventLine) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        if (fault == null) {
            for (String l : reply) line(out, l);
            return out.toByteArray();
        }
        switch (fault) {
            case DROP_REPLY, DISCONNECT, SILENCE -> { }
            case GARBAGE -> {
                byte[] noise = new byte[8 + random.nextInt(24)];
                random.nextBytes(noise);
                for (int i = 0; i < noise.length; i++) {
                    if (noise[i] == '\r' || noise[i] == '\n') noise[i] = '~';
                }
                noise[0] = (byte) 0xFF; // at least one byte a real ASCII line cannot contain
                out.writeBytes(noise);
                line(out, "");
                for (String l : reply) line(out, l);
            }
            case LONG_LINE -> {
                line(out, "H" + "3".repeat(299));
                for (String l : reply) line(out, l);
            }
            case NON_ASCII -> {
                byte[] first = (reply.get(0) + "\r\n").getBytes(StandardCharsets.US_ASCII);
                if (reply.size() == 1) {
                    // only OK>: spoil an extra line rather than the prompt
                    out.writeBytes(new byte[]{'H', '3', (byte) 0xB0, '0', '5', '\r', '\n'});
                    out.writeBytes(first);
                } else {
                    first[first.length / 2 - 1] |= (byte) 0x80;
                    out.writeBytes(first);
                    for (String l : reply.subList(1, reply.size())) line(out, l);
                }
            }
            case HALF_LINE -> {
                String first = reply.get(0);
                out.writeBytes(first.substring(0, Math.max(1, first.length() / 2)).getBytes(StandardCharsets.US_ASCII));
            }
            case MISSING_OK -> {
                for (String l : reply.subList(0, reply.size() - 1)) line(out, l);
            }
            case ERROR_REPLY -> {
                line(out, "RDERR");
                line(out, "OK>");
            }
            case EVENT_INSIDE_REPLY -> {
                if (reply.size() > 1) line(out, reply.get(0));
                line(out, eventLine);
                for (String l : reply.subList(reply.size() > 1 ? 1 : 0, reply.size())) line(out, l);
            }
            case DELAY -> {
                for (String l : reply) line(out, l);
            }
        }
        return out.toByteArray();
    }

    private static void line(ByteArrayOutputStream out, String l) {
        out.writeBytes(l.getBytes(StandardCharsets.ISO_8859_1));
        out.writeBytes(new byte[]{'\r', '\n'});
    }
}
