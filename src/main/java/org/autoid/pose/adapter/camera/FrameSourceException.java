package org.autoid.pose.adapter.camera;

/**
 * A grab that failed. {@link Kind#CORRUPT_FRAME}: one frame was bad (a JPEG that does not
 * decode, a file that cannot be read), the source goes on with the next. {@link Kind#LOST}: the
 * device or stream went away; the next grab tries to reopen it. {@link Kind#UNAVAILABLE}: the
 * source cannot work at all here (no camera, native library missing) — retrying will not help.
 */
public class FrameSourceException extends Exception {
    public enum Kind { CORRUPT_FRAME, LOST, UNAVAILABLE, CLOSED }

    private final Kind kind;

    public FrameSourceException(Kind kind, String message) {
        this(kind, message, null);
    }

    public FrameSourceException(Kind kind, String message, Throwable cause) {
        super(message, cause);
        this.kind = kind;
    }

    public Kind kind() {
        return kind;
    }
}
