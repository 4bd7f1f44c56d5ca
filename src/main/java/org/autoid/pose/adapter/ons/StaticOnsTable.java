package org.autoid.pose.adapter.ons;

import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.NaptrSelection;
import org.autoid.pose.core.autoid.OnsName;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.net.URI;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CompletableFuture;

/**
 * The embedded ONS used when no DNS server is configured: a text file, one entry a line,
 * {@code KEY [SERVICE] URL}, {@code #} comments. KEY is an EPC class
 * ({@code urn:epc:idpat:gid:95100000.12345.*}) or its ONS domain
 * ({@code 12345.95100000.gid.id.onsepc.com}); SERVICE defaults to {@code EPC+pml}; a relative URL
 * is resolved against the table's own location ({@code file:} or {@code classpath:}). Several
 * lines for one key give several URLs, in file order.
 */
public final class StaticOnsTable implements OnsResolver {
    /** The table shipped in the jar, pointing at the sample box's PML in the jar. */
    public static final String EMBEDDED_RESOURCE = "autoid/ons-table.txt";

    private record Entry(String key, String service, URI url) {}

    private final List<Entry> entries;
    private final String root;
    private final String source;

    private StaticOnsTable(List<Entry> entries, String root, String source) {
        this.entries = List.copyOf(entries);
        this.root = OnsName.normalizeRoot(root);
        this.source = source;
    }

    public static StaticOnsTable load(Path file) {
        return load(file, OnsName.DEFAULT_ROOT);
    }

    public static StaticOnsTable load(Path file, String root) {
        try {
            return parse(Files.readString(file, StandardCharsets.UTF_8), file.toAbsolutePath().toUri(), root);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read static ONS table " + file + ": " + e.getMessage(), e);
        }
    }

    /** The jar's default table ({@value #EMBEDDED_RESOURCE}). */
    public static StaticOnsTable embedded() {
        return loadResource(EMBEDDED_RESOURCE, OnsName.DEFAULT_ROOT);
    }

    public static StaticOnsTable loadResource(String resource, String root) {
        try (InputStream in = StaticOnsTable.class.getClassLoader().getResourceAsStream(resource)) {
            if (in == null) throw new IllegalArgumentException("no static ONS table resource " + resource);
            return parse(new String(in.readAllBytes(), StandardCharsets.UTF_8), URI.create("classpath:/" + resource), root);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read static ONS table resource " + resource, e);
        }
    }

    /** @param base where the table lives; relative URLs resolve against it */
    public static StaticOnsTable parse(String text, URI base, String root) {
        List<Entry> entries = new ArrayList<>();
        String[] lines = text.split("\\R", -1);
        for (int i = 0; i < lines.length; i++) {
            String line = lines[i].strip();
            if (line.isEmpty() || line.startsWith("#")) continue;
            String[] cols = line.split("\\s+");
            if (cols.length < 2 || cols.length > 3) {
                throw new IllegalArgumentException(base + " line " + (i + 1) + ": expected KEY [SERVICE] URL, got '" + line + "'");
            }
            String key = normalizeKey(cols[0], base, i + 1);
            String service = cols.length == 3 ? cols[1] : NaptrSelection.PML_SERVICE;
            URI url;
            try {
                url = base.resolve(new URI(cols[cols.length - 1]));
            } catch (URISyntaxException e) {
                throw new IllegalArgumentException(base + " line " + (i + 1) + ": bad URL: " + e.getMessage(), e);
            }
            entries.add(new Entry(key, service, url));
        }
        return new StaticOnsTable(entries, root, base.toString());
    }

    private static String normalizeKey(String key, URI base, int line) {
        String k = key.toLowerCase(Locale.ROOT);
        if (k.startsWith("urn:epc:idpat:")) return "urn:epc:idpat:" + key.substring("urn:epc:idpat:".length());
        if (k.endsWith(".")) k = k.substring(0, k.length() - 1);
        if (k.matches("[a-z0-9-]+(\\.[a-z0-9-]+)*") && k.contains(".id.")) return k;
        throw new IllegalArgumentException(base + " line " + line + ": key must be urn:epc:idpat:... or an ONS domain, got '" + key + "'");
    }

    @Override
    public CompletableFuture<List<URI>> resolveAsync(Epc epc, String service) {
        try {
            return CompletableFuture.completedFuture(lookup(epc, service));
        } catch (OnsException e) {
            return CompletableFuture.failedFuture(e);
        }
    }

    private List<URI> lookup(Epc epc, String service) {
        String pattern = epc.epcClass().idpatUri();
        String domain = OnsName.of(epc, root);
        List<URI> urls = entries.stream()
                .filter(e -> e.key().equals(pattern) || e.key().equals(domain))
                .filter(e -> e.service().equalsIgnoreCase(service))
                .map(Entry::url).toList();
        if (urls.isEmpty()) {
            throw new OnsNoMatchingRecordException(epc, domain, "no entry for " + pattern + " or " + domain
                    + " with service \"" + service + "\" in the static ONS table " + source, null);
        }
        return urls;
    }

    /**
     * The table's entries for this EPC's class shown as the NAPTR records a DNS server would serve
     * for them (order and preference by file order, flags {@code u}, the regexp {@code !^.*$!URL!}).
     */
    @Override
    public OnsAnswer explain(Epc epc, String service) {
        String pattern = epc.epcClass().idpatUri();
        String domain = OnsName.of(epc, root);
        List<org.autoid.pose.core.autoid.NaptrRecord> records = new ArrayList<>();
        for (Entry e : entries) {
            if (e.key().equals(pattern) || e.key().equals(domain)) {
                records.add(new org.autoid.pose.core.autoid.NaptrRecord(records.size(), 0, "u", e.service(),
                        "!^.*$!" + e.url() + "!", ".", 0));
            }
        }
        var verdicts = NaptrSelection.explain(records, service);
        String from = "static ONS table " + source;
        try {
            return new OnsAnswer(domain, from, verdicts, lookup(epc, service), java.util.Optional.empty());
        } catch (OnsException e) {
            return new OnsAnswer(domain, from, verdicts, List.of(), java.util.Optional.of(e));
        }
    }

    /** Where the table came from. */
    public String source() { return source; }
}
