package org.autoid.pose.core.autoid;

import java.util.Locale;

/** Parses pure-identity ({@code urn:epc:id:}) and tag ({@code urn:epc:tag:}) URIs (TDS §6, §12). */
final class EpcUris {
    private EpcUris() {}

    static Epc parse(String text) {
        if (text == null) throw new EpcFormatException("no EPC URI given", "null");
        String uri = text.trim();
        String[] parts = uri.split(":", -1);
        // urn : epc : id|tag : scheme : fields
        if (parts.length != 5 || !parts[0].equalsIgnoreCase("urn") || !parts[1].equalsIgnoreCase("epc")) {
            throw new EpcFormatException("not an EPC URI (expected urn:epc:id:SCHEME:FIELDS or urn:epc:tag:SCHEME-96:FIELDS)", text);
        }
        String kind = parts[2].toLowerCase(Locale.ROOT);
        String schemeName = parts[3].toLowerCase(Locale.ROOT);
        String[] f = parts[4].split("\\.", -1);
        try {
            return switch (kind) {
                case "id" -> pure(EpcScheme.byPureName(schemeName).orElseThrow(() ->
                        new EpcFormatException("unsupported pure-identity scheme '" + parts[3] + "' (supported: gid, sgtin, sscc)", text)), f, text);
                case "tag" -> tag(EpcScheme.byTagName(schemeName).orElseThrow(() ->
                        new EpcFormatException("unsupported tag scheme '" + parts[3] + "' (supported: gid-96, sgtin-96, sscc-96)", text)), f, text);
                default -> throw new EpcFormatException("EPC URI must be urn:epc:id:... or urn:epc:tag:..., not urn:epc:" + parts[2], text);
            };
        } catch (EpcFormatException e) {
            throw e;
        } catch (IllegalArgumentException e) {
            throw new EpcFormatException(e.getMessage(), text);
        }
    }

    private static Epc pure(EpcScheme scheme, String[] f, String text) {
        return switch (scheme) {
            case GID_96 -> gid(f, text);
            case SGTIN_96 -> {
                count(f, 3, "urn:epc:id:sgtin:CompanyPrefix.ItemReference.Serial", text);
                yield new Sgtin96(0, f[0], f[1], number("SGTIN-96 serial", f[2]));
            }
            case SSCC_96 -> {
                count(f, 2, "urn:epc:id:sscc:CompanyPrefix.SerialReference", text);
                yield new Sscc96(0, f[0], f[1]);
            }
        };
    }

    private static Epc tag(EpcScheme scheme, String[] f, String text) {
        return switch (scheme) {
            case GID_96 -> gid(f, text);
            case SGTIN_96 -> {
                count(f, 4, "urn:epc:tag:sgtin-96:Filter.CompanyPrefix.ItemReference.Serial", text);
                yield new Sgtin96(filter(f[0]), f[1], f[2], number("SGTIN-96 serial", f[3]));
            }
            case SSCC_96 -> {
                count(f, 3, "urn:epc:tag:sscc-96:Filter.CompanyPrefix.SerialReference", text);
                yield new Sscc96(filter(f[0]), f[1], f[2]);
            }
        };
    }

    private static Epc gid(String[] f, String text) {
        count(f, 3, "GID fields GeneralManager.ObjectClass.Serial", text);
        return new Gid96(number("GID general manager", f[0]), number("GID object class", f[1]), number("GID serial", f[2]));
    }

    private static void count(String[] f, int n, String form, String text) {
        if (f.length != n) throw new EpcFormatException("expected " + n + " dot-separated fields (" + form + "), found " + f.length, text);
    }

    private static int filter(String s) {
        if (!s.matches("[0-7]")) throw new IllegalArgumentException("filter value must be one digit 0..7, was '" + s + "'");
        return s.charAt(0) - '0';
    }

    /** TDS NumericComponent: decimal, no leading zeros (only "0" itself may start with 0). */
    private static long number(String field, String s) {
        if (!s.matches("0|[1-9][0-9]*")) {
            throw new IllegalArgumentException(field + " must be a decimal number without leading zeros, was '" + s + "'");
        }
        if (s.length() > 18) throw new IllegalArgumentException(field + " " + s + " out of range");
        return Long.parseLong(s);
    }
}
