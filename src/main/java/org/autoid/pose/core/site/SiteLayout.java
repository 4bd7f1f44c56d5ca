package org.autoid.pose.core.site;

import java.util.ArrayList;
import java.util.List;

/**
 * A simulated site: stations on a grid whose reader fields overlap their neighbours', and a
 * conveyor route that runs through every field, row by row (a serpentine), then back to its
 * start. Boxes travel the route at a constant speed, spread evenly along it.
 */
public final class SiteLayout {
    /** One station: its id, where its table frame lies on the site, and its reader field (a disc, site metres). */
    public record StationSpot(String id, SiteTransform pose, double fieldX, double fieldY, double fieldRadius) {
        public boolean inField(double x, double y) {
            double dx = x - fieldX, dy = y - fieldY;
            return dx * dx + dy * dy <= fieldRadius * fieldRadius;
        }
    }

    /** A point of the route: position and heading (degrees). */
    public record RoutePoint(double x, double y, double headingDeg) {}

    private final List<StationSpot> stations;
    private final double[] px, py, cum;

    private SiteLayout(List<StationSpot> stations, List<double[]> route) {
        this.stations = List.copyOf(stations);
        px = new double[route.size()];
        py = new double[route.size()];
        cum = new double[route.size()];
        for (int i = 0; i < route.size(); i++) {
            px[i] = route.get(i)[0];
            py[i] = route.get(i)[1];
            if (i > 0) cum[i] = cum[i - 1] + Math.hypot(px[i] - px[i - 1], py[i] - py[i - 1]);
        }
    }

    /**
     * {@code n} stations, {@code ceil(sqrt n)} to a row, fields {@code spacing} apart (fields of
     * {@code radius} overlap when spacing &lt; 2 radius). A station's field sits at
     * ({@code fieldX}, {@code fieldY}) of its table frame (the station's AntennaField); the tables
     * are turned 0°, 90°, 180°, 270° in turn, so the site transform is exercised.
     */
    public static SiteLayout grid(int n, double spacing, double fieldX, double fieldY, double radius) {
        if (n < 1) throw new IllegalArgumentException("--stations must be >= 1");
        int cols = (int) Math.ceil(Math.sqrt(n));
        List<StationSpot> st = new ArrayList<>();
        List<double[]> route = new ArrayList<>();
        int rows = (n + cols - 1) / cols;
        for (int i = 0; i < n; i++) {
            int r = i / cols, c = r % 2 == 0 ? i % cols : cols - 1 - i % cols; // serpentine numbering follows the conveyor
            double cx = c * spacing, cy = r * spacing, yaw = 90.0 * (i % 4);
            double a = Math.toRadians(yaw);
            // origin such that the table's field point lands on (cx, cy)
            double ox = cx - (Math.cos(a) * fieldX - Math.sin(a) * fieldY), oy = cy - (Math.sin(a) * fieldX + Math.cos(a) * fieldY);
            st.add(new StationSpot(String.format(java.util.Locale.ROOT, "st%03d", i + 1), new SiteTransform(ox, oy, yaw), cx, cy, radius));
        }
        double lead = 2 * radius;
        for (int r = 0; r < rows; r++) {
            double y = r * spacing;
            double left = -lead, right = (cols - 1) * spacing + lead;
            if (r % 2 == 0) {
                route.add(new double[] {left, y});
                route.add(new double[] {right, y});
            } else {
                route.add(new double[] {right, y});
                route.add(new double[] {left, y});
            }
        }
        route.add(new double[] {route.get(route.size() - 1)[0], rows * spacing}); // the return run, outside every field
        route.add(new double[] {-lead - spacing, rows * spacing});
        route.add(new double[] {-lead - spacing, 0});
        route.add(route.get(0));
        return new SiteLayout(st, route);
    }

    public List<StationSpot> stations() {
        return stations;
    }

    public double routeLength() {
        return cum[cum.length - 1];
    }

    /** The point at arc length {@code s} (wrapped onto the closed route). */
    public RoutePoint at(double s) {
        double len = routeLength();
        double u = ((s % len) + len) % len;
        int i = 1;
        while (i < cum.length - 1 && cum[i] < u) i++;
        double seg = cum[i] - cum[i - 1];
        double f = seg == 0 ? 0 : (u - cum[i - 1]) / seg;
        double x = px[i - 1] + f * (px[i] - px[i - 1]), y = py[i - 1] + f * (py[i] - py[i - 1]);
        return new RoutePoint(x, y, Angles.normalize(Math.toDegrees(Math.atan2(py[i] - py[i - 1], px[i] - px[i - 1]))));
    }
}
