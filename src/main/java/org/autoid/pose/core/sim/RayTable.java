package org.autoid.pose.core.sim;

import org.autoid.pose.core.geometry.ExactCamera;

import java.util.LinkedHashMap;
import java.util.Map;

/**
 * Undistorted normalized coordinates (x, y) of every pixel centre (i + 0.5, j + 0.5), for one set
 * of intrinsics. The lens inversion (Newton per pixel) is the costliest part of a sample and
 * depends neither on the tilt nor on the scene, so it is computed once and shared by all frames
 * with the same intrinsics (a small LRU cache; entries are immutable once published).
 */
final class RayTable {
    record Key(int w, int h, double cx, double cy, double fx, double fy, double k) {}

    final double[] xn, yn;

    private RayTable(Key key) {
        int n = key.w * key.h;
        xn = new double[n];
        yn = new double[n];
        for (int j = 0, i = 0; j < key.h; j++)
            for (int x = 0; x < key.w; x++, i++) {
                double[] q = undistort(x + 0.5, j + 0.5, key.cx, key.cy, key.fx, key.fy, key.k);
                xn[i] = q[0];
                yn[i] = q[1];
            }
    }

    private static final int CAPACITY = 6;
    private static final Map<Key, RayTable> CACHE = new LinkedHashMap<>(16, 0.75f, true) {
        @Override protected boolean removeEldestEntry(Map.Entry<Key, RayTable> e) { return size() > CAPACITY; }
    };

    static RayTable of(Key key) {
        synchronized (CACHE) {
            RayTable t = CACHE.get(key);
            if (t != null) return t;
        }
        RayTable t = new RayTable(key); // outside the lock: two threads may both build it; either result is identical
        synchronized (CACHE) {
            CACHE.putIfAbsent(key, t);
            return CACHE.get(key);
        }
    }

    /**
     * Distorted pixel → undistorted normalized, inverting geometry.md's {@code r_d = r (1 + k r²)} by
     * {@link ExactCamera#undistortScale}.
     */
    static double[] undistort(double u, double v, double cx, double cy, double fx, double fy, double k) {
        double xn = (u - cx) / fx, yn = (v - cy) / fy;
        if (k != 0) {
            double s = ExactCamera.undistortScale(Math.sqrt(xn * xn + yn * yn), k);
            xn *= s;
            yn *= s;
        }
        return new double[] {xn, yn};
    }
}
