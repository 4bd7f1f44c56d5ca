package org.autoid.pose.core.vision;

/**
 * One marker's figures in a reused slot: the detector's own per level, and a {@link ReusableDetection}'s per frame
 * (issue 16: a frame allocates no marker until someone keeps one, {@link #observation}).
 */
final class MarkerSlot {
    int side;
    double u, v, angleImgDeg, modulePx, quality, edgeRmsPx;
    final double[] corners = new double[8];
    final int[] bits = new int[5];
    Polarity polarity;
    ThresholdSelector.Method method;

    MarkerSlot set(int side, double u, double v, double angleImgDeg, double[] corners, double modulePx, double quality,
                   Polarity polarity, ThresholdSelector.Method method, int[] bits, double edgeRmsPx) {
        this.side = side; this.u = u; this.v = v; this.angleImgDeg = angleImgDeg; this.modulePx = modulePx; this.quality = quality;
        this.edgeRmsPx = edgeRmsPx; this.polarity = polarity; this.method = method;
        System.arraycopy(corners, 0, this.corners, 0, 8);
        System.arraycopy(bits, 0, this.bits, 0, 5);
        return this;
    }

    MarkerSlot copyOf(MarkerSlot o) {
        return set(o.side, o.u, o.v, o.angleImgDeg, o.corners, o.modulePx, o.quality, o.polarity, o.method, o.bits, o.edgeRmsPx);
    }

    /** The slot as an observation of its own (a new object, its arrays copied). */
    MarkerObservation observation() {
        return new MarkerObservation(side, u, v, angleImgDeg, corners, modulePx, quality, polarity, method, bits, edgeRmsPx);
    }
}
