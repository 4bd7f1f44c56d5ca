package org.autoid.pose.station;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.adapter.files.PoseRecord;
import org.autoid.pose.core.pose.FramePose;

import java.util.ArrayList;
import java.util.List;

/**
 * Frame events as the station's JSON lines: the batch's keys in the batch's order
 * ({@link PoseRecord}), then {@code frame_seq}, {@code time}, {@code t_capture_ms},
 * {@code t_wait_ms}, {@code t_detect_ms}, {@code t_pose_ms}, {@code latency_ms},
 * {@code dropped}, {@code tags}, then {@code track_id}, {@code bound_by} (and {@code reader} while it is not connected). {@code image} is the frame's file when it has one, else the source and the frame number. One line per tag in the field (so a frame with two boxes gives
 * two lines with the same {@code frame_seq}); a frame with no tag gives one line with status
 * {@code no-tag}.
 */
public final class StationJson {
    private static final ObjectMapper MAPPER = new ObjectMapper();

    private StationJson() {}

    public static List<ObjectNode> lines(FrameEvent e, double moduleTolerance) {
        FrameInfo f = e.frame();
        String image = f.name() != null ? f.name() : f.source() + "#" + f.seq();
        List<ObjectNode> out = new ArrayList<>();
        if (e.results().isEmpty()) {
            PoseRecord r = new PoseRecord(image, "no-tag", "no tag in the reader's field", null, null, null, null, null, null,
                    null, null, null, null, null, null, null, null, null);
            out.add(identity(withTimings(MAPPER.valueToTree(r), e, 0), null, e));
            return out;
        }
        for (TagResult t : e.results()) {
            PoseRecord r;
            FramePose fp = t.pose();
            if (fp != null) r = PoseRecord.of(image, t.epcText(), fp, moduleTolerance);
            else r = new PoseRecord(image, t.status().word, t.message(), t.epcText(), null, null, null, null, null, null,
                    null, null, null, null, null, null, null, null);
            out.add(identity(withTimings(MAPPER.valueToTree(r), e, e.results().size()), t, e));
        }
        return out;
    }

    /**
     * Issue 13, after the existing keys: {@code track_id} (the table track the pose comes from, null for
     * none) and {@code bound_by} ({@code module}, {@code arrival}, {@code zone}, null when unbound); then,
     * only while the reader is not connected, {@code reader} with its state.
     */
    private static ObjectNode identity(ObjectNode o, TagResult t, FrameEvent e) {
        if (t == null || t.trackId() < 0) o.putNull("track_id");
        else o.put("track_id", t.trackId());
        if (t == null || t.boundBy() == null) o.putNull("bound_by");
        else o.put("bound_by", t.boundBy());
        if (e.frame().reader() != null) o.put("reader", e.frame().reader());
        return o;
    }

    private static ObjectNode withTimings(ObjectNode o, FrameEvent e, int tags) {
        FrameInfo f = e.frame();
        FrameInfo.Timings t = f.timings();
        o.put("frame_seq", f.seq());
        o.put("time", f.time().toString());
        o.put("t_capture_ms", round(t.captureMs()));
        o.put("t_wait_ms", round(t.waitMs()));
        o.put("t_detect_ms", round(t.detectMs()));
        o.put("t_pose_ms", round(t.poseMs()));
        o.put("latency_ms", round(t.latencyMs()));
        o.put("dropped", f.dropped());
        o.put("tags", tags);
        return o;
    }

    private static double round(double v) {
        return Math.round(v * 1000) / 1000.0;
    }

    public static String toLine(ObjectNode o) {
        try {
            return MAPPER.writeValueAsString(o);
        } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
    }
}
