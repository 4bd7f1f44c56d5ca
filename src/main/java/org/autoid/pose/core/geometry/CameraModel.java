package org.autoid.pose.core.geometry;

/** Maps between image pixels and points on horizontal planes of the world (geometry.md). */
public interface CameraModel {
    CameraParams params();

    /**
     * The world point on the plane {@code z = planeZ} seen at distorted (raw) pixel (u, v),
     * or null if that pixel's ray does not meet the plane in front of the camera.
     */
    Vec3 pixelToPlane(double u, double v, double planeZ);
}
