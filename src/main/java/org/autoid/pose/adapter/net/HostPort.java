package org.autoid.pose.adapter.net;

import java.net.InetSocketAddress;

/**
 * A {@code host}, {@code host:port}, {@code [v6addr]:port} or bare IPv6 address as typed by a user,
 * with the service's own port when none is given (BRI 2189, DNS 53). The one parser of such text.
 */
public record HostPort(String host, int port) {
    public HostPort {
        if (host == null || host.isEmpty()) throw new IllegalArgumentException("no host");
        if (port < 1 || port > 65535) throw new IllegalArgumentException("port must be 1..65535, was " + port);
    }

    /** Parses {@code text}; a bare IPv6 address (more than one colon, no brackets) is a host without a port. */
    public static HostPort parse(String text, int defaultPort) {
        String s = text == null ? "" : text.strip();
        String host = s;
        int port = defaultPort;
        if (s.startsWith("[")) {
            int close = s.indexOf(']');
            if (close < 0) throw bad(text, "no closing ]");
            host = s.substring(1, close);
            if (close + 1 < s.length()) {
                if (s.charAt(close + 1) != ':') throw bad(text, "expected :PORT after ]");
                port = parsePort(s.substring(close + 2), text);
            }
        } else if (s.indexOf(':') >= 0 && s.indexOf(':') == s.lastIndexOf(':')) {
            host = s.substring(0, s.indexOf(':'));
            port = parsePort(s.substring(s.indexOf(':') + 1), text);
        }
        if (host.isEmpty()) throw bad(text, "no host");
        return new HostPort(host, port);
    }

    /** An unresolved-if-need-be socket address (resolved now, as {@link InetSocketAddress} does). */
    public InetSocketAddress socketAddress() {
        return new InetSocketAddress(host, port);
    }

    @Override
    public String toString() {
        return (host.indexOf(':') >= 0 ? "[" + host + "]" : host) + ":" + port;
    }

    private static int parsePort(String p, String whole) {
        try {
            int port = Integer.parseInt(p);
            if (port >= 1 && port <= 65535) return port;
        } catch (NumberFormatException ignored) {
            // below
        }
        throw bad(whole, "port must be 1..65535");
    }

    private static IllegalArgumentException bad(String text, String why) {
        return new IllegalArgumentException("bad address '" + text + "': " + why);
    }
}
