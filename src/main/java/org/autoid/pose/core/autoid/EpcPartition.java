package org.autoid.pose.core.autoid;

/** TDS partition tables: how a partition value 0..6 splits the company prefix from the next field. */
enum EpcPartition {
    /** TDS table 14-2: 44 bits, 13 digits. */
    SGTIN("SGTIN", new int[]{40, 37, 34, 30, 27, 24, 20}, new int[]{4, 7, 10, 14, 17, 20, 24}, 13),
    /** TDS table 14-5: 58 bits, 17 digits. */
    SSCC("SSCC", new int[]{40, 37, 34, 30, 27, 24, 20}, new int[]{18, 21, 24, 28, 31, 34, 38}, 17);

    private final String name;
    private final int[] prefixBits, otherBits;
    private final int totalDigits;

    EpcPartition(String name, int[] prefixBits, int[] otherBits, int totalDigits) {
        this.name = name;
        this.prefixBits = prefixBits;
        this.otherBits = otherBits;
        this.totalDigits = totalDigits;
    }

    int prefixBits(int p) { return prefixBits[p]; }
    int otherBits(int p) { return otherBits[p]; }
    int prefixDigits(int p) { return 12 - p; }
    int otherDigits(int p) { return totalDigits - prefixDigits(p); }
    int totalDigits() { return totalDigits; }

    /** The partition fixed by a company prefix's digit count (6..12 digits). */
    int partitionForPrefix(String companyPrefix) {
        EpcFields.checkDigitString(name + " company prefix", companyPrefix);
        int p = 12 - companyPrefix.length();
        if (p < 0 || p > 6) {
            throw new IllegalArgumentException(name + " company prefix must have 6 to 12 digits, has "
                    + companyPrefix.length() + " (" + companyPrefix + ")");
        }
        return p;
    }
}
