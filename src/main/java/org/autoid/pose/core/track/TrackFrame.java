package org.autoid.pose.core.track;

import java.util.List;

/**
 * The tracker's answer for one frame: every track that is alive (tentative, confirmed, lost) plus
 * those that died in this frame (state {@link TrackState#DEAD}, reported once), the ids born and
 * died now, and the pairs of tracks that came too close to keep apart in this frame.
 */
public record TrackFrame(double time, List<Track> tracks, List<Long> births, List<Long> deaths, List<Contest> contests) {
    /** Two tracks one sighting could belong to (or one track with two sightings in its gate: {@code b} = -1). */
    public record Contest(long a, long b, String why) {}

    public TrackFrame {
        tracks = List.copyOf(tracks);
        births = List.copyOf(births);
        deaths = List.copyOf(deaths);
        contests = List.copyOf(contests);
    }

    public Track track(long id) {
        for (Track t : tracks) if (t.id() == id) return t;
        return null;
    }
}
