package org.autoid.pose.core.pose;

/** Outcome of one frame, with the word scripts see in the {@code status} field. */
public enum FrameStatus {
    OK("ok"), NO_MARKER("no-marker"), AMBIGUOUS("ambiguous"), ERROR("error");

    public final String word;

    FrameStatus(String word) { this.word = word; }
}
