package org.autoid.pose.core.autoid;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;

/**
 * The ONS domain name of an EPC (ONS 1.0.1 §5.2): drop the serial, reverse the remaining fields,
 * append the scheme, {@code id} and the root, e.g. {@code urn:epc:id:sgtin:0614141.000024.400} →
 * {@code 000024.0614141.sgtin.id.onsepc.com}.
 */
public final class OnsName {
    /** The root ONS 1.0.1 names; a setting, since private ONS hierarchies use their own. */
    public static final String DEFAULT_ROOT = "onsepc.com";

    private OnsName() {}

    public static String of(Epc epc, String root) {
        return of(epc.epcClass(), root);
    }

    public static String of(EpcClass epcClass, String root) {
        List<String> labels = new ArrayList<>(epcClass.fields());
        Collections.reverse(labels);
        labels.add(epcClass.scheme().pureName());
        labels.add("id");
        labels.add(normalizeRoot(root));
        return String.join(".", labels);
    }

    /** Lower case, without a trailing dot; rejects empty labels. */
    public static String normalizeRoot(String root) {
        String r = root == null ? "" : root.trim().toLowerCase(Locale.ROOT);
        if (r.endsWith(".")) r = r.substring(0, r.length() - 1);
        if (r.isEmpty() || r.startsWith(".") || r.contains("..") || !r.matches("[a-z0-9.-]+")) {
            throw new IllegalArgumentException("not a valid ONS root domain: '" + root + "'");
        }
        return r;
    }
}
