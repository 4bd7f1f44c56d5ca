package org.autoid.pose.core.geometry;

/**
 * A pose found from one marker, with the evidence for it.
 *
 * @param pose            the box's pose
 * @param moduleLongM     module measured along the marker's axis on the plane of its side (metres)
 * @param moduleShortM    module measured across the axis
 * @param moduleFit       worst relative deviation of the two from the PML's module
 */
public record PoseEstimate(Pose pose, double moduleLongM, double moduleShortM, double moduleFit) {}
