package org.autoid.pose.core.geometry;

/** A proper rotation as a row-major 3×3 matrix, with its unit quaternion (w, x, y, z). */
public record Rotation(double[] m) {
    public Rotation {
        if (m.length != 9) throw new IllegalArgumentException("rotation needs 9 entries");
        m = m.clone();
    }

    /** The rotation taking the orthonormal right-handed pair (a, n) of one frame onto (a2, n2). */
    public static Rotation mapping(Vec3 a, Vec3 n, Vec3 a2, Vec3 n2) {
        Vec3 b = n.cross(a), b2 = n2.cross(a2);
        // R = W · Bᵀ with B = [a b n], W = [a2 b2 n2] as columns.
        Vec3[] bs = {a, b, n}, ws = {a2, b2, n2};
        double[] r = new double[9];
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                double s = 0;
                for (int k = 0; k < 3; k++) s += comp(ws[k], i) * comp(bs[k], j);
                r[i * 3 + j] = s;
            }
        return new Rotation(r);
    }

    private static double comp(Vec3 v, int i) { return i == 0 ? v.x() : i == 1 ? v.y() : v.z(); }

    /** A copy: a record would hand out its internal array, letting callers mutate the rotation. */
    @Override public double[] m() { return m.clone(); }

    // A record compares array components by reference; rotations are equal when their entries are.
    @Override public boolean equals(Object o) { return o instanceof Rotation r && java.util.Arrays.equals(m, r.m); }
    @Override public int hashCode() { return java.util.Arrays.hashCode(m); }
    @Override public String toString() { return "Rotation" + java.util.Arrays.toString(m); }

    public Vec3 apply(Vec3 v) {
        return new Vec3(m[0] * v.x() + m[1] * v.y() + m[2] * v.z(),
                m[3] * v.x() + m[4] * v.y() + m[5] * v.z(),
                m[6] * v.x() + m[7] * v.y() + m[8] * v.z());
    }

    public double get(int row, int col) { return m[row * 3 + col]; }

    /** Unit quaternion (w, x, y, z) with w ≥ 0 (Shepperd's method, numerically stable). */
    public double[] quaternion() {
        double t = m[0] + m[4] + m[8], w, x, y, z;
        if (t > 0) {
            double s = Math.sqrt(t + 1) * 2;
            w = 0.25 * s; x = (m[7] - m[5]) / s; y = (m[2] - m[6]) / s; z = (m[3] - m[1]) / s;
        } else if (m[0] > m[4] && m[0] > m[8]) {
            double s = Math.sqrt(1 + m[0] - m[4] - m[8]) * 2;
            w = (m[7] - m[5]) / s; x = 0.25 * s; y = (m[1] + m[3]) / s; z = (m[2] + m[6]) / s;
        } else if (m[4] > m[8]) {
            double s = Math.sqrt(1 + m[4] - m[0] - m[8]) * 2;
            w = (m[2] - m[6]) / s; x = (m[1] + m[3]) / s; y = 0.25 * s; z = (m[5] + m[7]) / s;
        } else {
            double s = Math.sqrt(1 + m[8] - m[0] - m[4]) * 2;
            w = (m[3] - m[1]) / s; x = (m[2] + m[6]) / s; y = (m[5] + m[7]) / s; z = 0.25 * s;
        }
        if (w < 0) { w = -w; x = -x; y = -y; z = -z; }
        double n = Math.sqrt(w * w + x * x + y * y + z * z);
        return new double[] {w / n, x / n, y / n, z / n};
    }
}
