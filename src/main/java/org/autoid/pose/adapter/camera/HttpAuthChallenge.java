package org.autoid.pose.adapter.camera;

import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.security.SecureRandom;
import java.util.ArrayList;
import java.util.Base64;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * One HTTP authentication challenge from a {@code WWW-Authenticate} header and the {@code Authorization}
 * answering it: Basic (RFC 7617) and Digest (RFC 7616: MD5, SHA-256 and their {@code -sess} variants,
 * {@code qop=auth} or none). The JDK's {@code HttpClient} only does Basic, through an
 * {@code Authenticator} that cannot be told apart per request; IP cameras mostly ask for Digest.
 *
 * @param scheme lower case ({@code basic}, {@code digest}, ...)
 * @param params lower-case names, unquoted values
 */
public record HttpAuthChallenge(String scheme, Map<String, String> params) {
    private static final SecureRandom RANDOM = new SecureRandom();

    /** All challenges in the headers' values (one header may hold several, comma-separated). */
    public static List<HttpAuthChallenge> parse(List<String> headerValues) {
        List<HttpAuthChallenge> out = new ArrayList<>();
        for (String v : headerValues) parseInto(v, out);
        return out;
    }

    /** The one to answer: Digest (the strongest we speak) over Basic; null when neither is offered. */
    public static HttpAuthChallenge best(List<HttpAuthChallenge> challenges) {
        HttpAuthChallenge basic = null;
        for (HttpAuthChallenge c : challenges) {
            if (c.scheme.equals("digest") && c.digestAlgorithm() != null) return c;
            if (c.scheme.equals("basic") && basic == null) basic = c;
        }
        return basic;
    }

    /** The {@code Authorization} value for {@code method requestTarget} (the path and query sent). */
    public String authorization(CameraCredentials who, String method, String requestTarget) {
        if (scheme.equals("basic")) {
            return "Basic " + Base64.getEncoder().encodeToString((who.user() + ":" + who.password()).getBytes(StandardCharsets.UTF_8));
        }
        if (!scheme.equals("digest")) throw new IllegalStateException("cannot answer " + scheme);
        String alg = digestAlgorithm();
        String realm = params.getOrDefault("realm", ""), nonce = params.getOrDefault("nonce", "");
        String cnonce = HexFormat.of().formatHex(randomBytes(8)), nc = "00000001";
        boolean auth = qopAuth();
        String ha1 = hash(alg, who.user() + ":" + realm + ":" + who.password());
        if (alg.endsWith("-SESS")) ha1 = hash(alg, ha1 + ":" + nonce + ":" + cnonce);
        String ha2 = hash(alg, method + ":" + requestTarget);
        String response = auth ? hash(alg, ha1 + ":" + nonce + ":" + nc + ":" + cnonce + ":auth:" + ha2)
                : hash(alg, ha1 + ":" + nonce + ":" + ha2);
        StringBuilder sb = new StringBuilder("Digest username=").append(quote(who.user()))
                .append(", realm=").append(quote(realm)).append(", nonce=").append(quote(nonce))
                .append(", uri=").append(quote(requestTarget)).append(", algorithm=").append(params.getOrDefault("algorithm", "MD5"))
                .append(", response=").append(quote(response));
        if (auth) sb.append(", qop=auth, nc=").append(nc).append(", cnonce=").append(quote(cnonce));
        if (params.containsKey("opaque")) sb.append(", opaque=").append(quote(params.get("opaque")));
        return sb.toString();
    }

    /** Upper-case algorithm name if we speak it (default MD5), else null. */
    String digestAlgorithm() {
        String a = params.getOrDefault("algorithm", "MD5").toUpperCase(Locale.ROOT);
        return switch (a) {
            case "MD5", "MD5-SESS", "SHA-256", "SHA-256-SESS" -> a;
            default -> null;
        };
    }

    private boolean qopAuth() {
        String q = params.get("qop");
        if (q == null) return false;
        for (String s : q.split(",")) if (s.trim().equalsIgnoreCase("auth")) return true;
        return false;
    }

    static String hash(String alg, String s) {
        String base = alg.endsWith("-SESS") ? alg.substring(0, alg.length() - 5) : alg;
        try {
            return HexFormat.of().formatHex(MessageDigest.getInstance(base).digest(s.getBytes(StandardCharsets.UTF_8)));
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException(base + " missing from the JDK", e);
        }
    }

    private static byte[] randomBytes(int n) {
        byte[] b = new byte[n];
        RANDOM.nextBytes(b);
        return b;
    }

    private static String quote(String s) {
        return "\"" + s.replace("\\", "\\\\").replace("\"", "\\\"") + "\"";
    }

    /** RFC 9110 §11.6.1: {@code scheme token68 | scheme auth-param *( "," auth-param )}, challenges comma-separated. */
    private static void parseInto(String v, List<HttpAuthChallenge> out) {
        int i = 0, n = v.length();
        String scheme = null;
        Map<String, String> params = null;
        while (i < n) {
            while (i < n && (v.charAt(i) == ',' || Character.isWhitespace(v.charAt(i)))) i++;
            int start = i;
            while (i < n && v.charAt(i) != '=' && v.charAt(i) != ',' && !Character.isWhitespace(v.charAt(i))) i++;
            if (start == i) break;
            String token = v.substring(start, i);
            int j = i;
            while (j < n && Character.isWhitespace(v.charAt(j))) j++;
            if (j < n && v.charAt(j) == '=' && scheme != null && !(j + 1 < n && v.charAt(j + 1) == '=')) {
                // name=value of the current challenge
                i = j + 1;
                while (i < n && Character.isWhitespace(v.charAt(i))) i++;
                StringBuilder val = new StringBuilder();
                if (i < n && v.charAt(i) == '"') {
                    for (i++; i < n && v.charAt(i) != '"'; i++) {
                        if (v.charAt(i) == '\\' && i + 1 < n) i++;
                        val.append(v.charAt(i));
                    }
                    i++;
                } else {
                    while (i < n && v.charAt(i) != ',') val.append(v.charAt(i++));
                }
                params.put(token.toLowerCase(Locale.ROOT), val.toString().trim());
            } else if (j < n && v.charAt(j) == '=' && scheme != null) {
                // token68 (Basic never has parameters we need)
                while (i < n && v.charAt(i) != ',') i++;
            } else {
                if (scheme != null) out.add(new HttpAuthChallenge(scheme, params));
                scheme = token.toLowerCase(Locale.ROOT);
                params = new LinkedHashMap<>();
                i = j;
            }
        }
        if (scheme != null) out.add(new HttpAuthChallenge(scheme, params));
    }
}
