package org.autoid.pose.core.track;

/** A track's life: seen fewer than k times (tentative), followed (confirmed), missed (lost), gone (dead). */
public enum TrackState {
    TENTATIVE, CONFIRMED, LOST, DEAD;

    /** Confirmed or lost: a track that counts as a box on the table. */
    public boolean live() {
        return this == CONFIRMED || this == LOST;
    }
}
