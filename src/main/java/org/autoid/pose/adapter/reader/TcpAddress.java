package org.autoid.pose.adapter.reader;

/**
 * A reader's network address as a user types it: {@code host}, {@code host:port},
 * {@code [v6addr]:port} or a bare IPv6 address; the port defaults to the protocol's
 * (BRI 2189, LLRP 5084).
 */
public record TcpAddress(String host, int port) {

    public TcpAddress {
        if (host == null || host.isEmpty()) throw new IllegalArgumentException("no host");
        if (port < 1 || port > 65535) throw new IllegalArgumentException("port 1..65535: " + port);
    }

    public static TcpAddress parse(String hostAndPort, int defaultPort) {
        String s = hostAndPort.strip();
        String host = s;
        int port = defaultPort;
        if (s.startsWith("[")) {
            int close = s.indexOf(']');
            if (close < 0) throw new IllegalArgumentException("bad address: " + hostAndPort);
            host = s.substring(1, close);
            if (s.length() > close + 1) {
                if (s.charAt(close + 1) != ':') throw new IllegalArgumentException("bad address: " + hostAndPort);
                port = parsePort(s.substring(close + 2), hostAndPort);
            }
        } else if (s.indexOf(':') >= 0 && s.indexOf(':') == s.lastIndexOf(':')) {
            host = s.substring(0, s.indexOf(':'));
            port = parsePort(s.substring(s.indexOf(':') + 1), hostAndPort);
        }
        if (host.isEmpty()) throw new IllegalArgumentException("no host in: " + hostAndPort);
        return new TcpAddress(host, port);
    }

    private static int parsePort(String p, String whole) {
        try {
            int port = Integer.parseInt(p);
            if (port < 1 || port > 65535) throw new NumberFormatException();
            return port;
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("bad port in: " + whole);
        }
    }

    @Override
    public String toString() {
        return (host.indexOf(':') >= 0 ? "[" + host + "]" : host) + ":" + port;
    }
}
