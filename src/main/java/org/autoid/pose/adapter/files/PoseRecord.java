package org.autoid.pose.adapter.files;

import com.fasterxml.jackson.annotation.JsonProperty;
import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import org.autoid.pose.core.geometry.Pose;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.pose.FrameStatus;

/**
 * One output line of the batch (and, with timings, of the station): exactly the keys the batch
 * issue names, in that order. Fields that do not apply are null (JSON null, empty CSV cell).
 */
@JsonPropertyOrder({"image", "status", "message", "epc", "side_up", "side_down", "x_m", "y_m", "z_m", "yaw_deg",
        "qw", "qx", "qy", "qz", "u_px", "v_px", "angle_img_deg", "quality"})
public record PoseRecord(
        @JsonProperty("image") String image,
        @JsonProperty("status") String status,
        @JsonProperty("message") String message,
        @JsonProperty("epc") String epc,
        @JsonProperty("side_up") Integer sideUp,
        @JsonProperty("side_down") Integer sideDown,
        @JsonProperty("x_m") Double xM,
        @JsonProperty("y_m") Double yM,
        @JsonProperty("z_m") Double zM,
        @JsonProperty("yaw_deg") Double yawDeg,
        @JsonProperty("qw") Double qw,
        @JsonProperty("qx") Double qx,
        @JsonProperty("qy") Double qy,
        @JsonProperty("qz") Double qz,
        @JsonProperty("u_px") Double uPx,
        @JsonProperty("v_px") Double vPx,
        @JsonProperty("angle_img_deg") Double angleImgDeg,
        @JsonProperty("quality") Double quality) {

    public static PoseRecord of(String image, String epc, FramePose fp, double moduleTolerance) {
        if (fp.status() != FrameStatus.OK) {
            return new PoseRecord(image, fp.status().word, fp.message(), epc, null, null, null, null, null, null,
                    null, null, null, null, null, null, null, null);
        }
        Pose p = fp.estimate().pose();
        double[] q = p.rotation().quaternion();
        var m = fp.marker();
        return new PoseRecord(image, fp.status().word, fp.message(), epc, p.sideUp().number, p.sideDown().number,
                round(p.centre().x(), 7), round(p.centre().y(), 7), round(p.centre().z(), 7), round(p.yawDeg(), 4),
                round(q[0], 7), round(q[1], 7), round(q[2], 7), round(q[3], 7),
                round(m.u(), 3), round(m.v(), 3), round(m.angleImgDeg(), 4), round(fp.quality(moduleTolerance), 3));
    }

    public static PoseRecord error(String image, String epc, String message) {
        return of(image, epc, FramePose.error(message), 1);
    }

    private static double round(double v, int digits) {
        double s = Math.pow(10, digits);
        return Math.round(v * s) / s;
    }
}
