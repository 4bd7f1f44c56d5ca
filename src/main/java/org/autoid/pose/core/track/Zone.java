package org.autoid.pose.core.track;

import java.util.List;
import java.util.Locale;

/**
 * The part of the table one reader antenna covers, in table metres (world frame, geometry.md): a
 * circle or a simple polygon. A box is in the zone while its marker's centre, on the table, is.
 */
public sealed interface Zone {
    boolean contains(double x, double y);

    /** Metres from (x, y) to the zone's boundary: positive inside, negative outside. */
    double depth(double x, double y);

    /** A point inside, for drawing a label. */
    double[] centre();

    record Circle(double x, double y, double radius) implements Zone {
        public Circle {
            if (!Double.isFinite(x) || !Double.isFinite(y)) throw new IllegalArgumentException("circle centre must be finite");
            if (!(radius > 0) || Double.isInfinite(radius)) throw new IllegalArgumentException("circle radius must be > 0 m, was " + radius);
        }

        @Override
        public boolean contains(double px, double py) {
            double dx = px - x, dy = py - y;
            return dx * dx + dy * dy <= radius * radius;
        }

        @Override
        public double depth(double px, double py) {
            return radius - Math.hypot(px - x, py - y);
        }

        @Override
        public double[] centre() {
            return new double[] {x, y};
        }

        @Override
        public String toString() {
            return String.format(Locale.ROOT, "circle (%.3f, %.3f) r %.3f m", x, y, radius);
        }
    }

    /** Vertices in order (either direction); at least three, not closed explicitly. */
    record Polygon(List<double[]> points) implements Zone {
        public Polygon {
            if (points.size() < 3) throw new IllegalArgumentException("a polygon zone needs at least 3 points, has " + points.size());
            for (double[] p : points)
                if (p.length != 2 || !Double.isFinite(p[0]) || !Double.isFinite(p[1]))
                    throw new IllegalArgumentException("polygon points must be finite [x, y] pairs");
            points = points.stream().map(double[]::clone).toList();
        }

        /** Even-odd rule (ray casting along +x). */
        @Override
        public boolean contains(double px, double py) {
            boolean in = false;
            int n = points.size();
            for (int i = 0, j = n - 1; i < n; j = i++) {
                double[] a = points.get(i), b = points.get(j);
                if ((a[1] > py) != (b[1] > py) && px < (b[0] - a[0]) * (py - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
            }
            return in;
        }

        @Override
        public double depth(double px, double py) {
            double d = Double.POSITIVE_INFINITY;
            int n = points.size();
            for (int i = 0, j = n - 1; i < n; j = i++) {
                double[] a = points.get(i), b = points.get(j);
                double ex = b[0] - a[0], ey = b[1] - a[1], len2 = ex * ex + ey * ey;
                double u = len2 == 0 ? 0 : Math.max(0, Math.min(1, ((px - a[0]) * ex + (py - a[1]) * ey) / len2));
                d = Math.min(d, Math.hypot(px - a[0] - u * ex, py - a[1] - u * ey));
            }
            return contains(px, py) ? d : -d;
        }

        @Override
        public double[] centre() {
            double sx = 0, sy = 0;
            for (double[] p : points) { sx += p[0]; sy += p[1]; }
            return new double[] {sx / points.size(), sy / points.size()};
        }

        @Override
        public String toString() {
            StringBuilder sb = new StringBuilder("polygon");
            for (double[] p : points) sb.append(String.format(Locale.ROOT, " (%.3f, %.3f)", p[0], p[1]));
            return sb.append(" m").toString();
        }
    }
}
