package org.autoid.pose.core.print;

import java.util.Objects;

/**
 * A drawing that cannot be made as asked: a typed {@link Reason} and a message with the sizes.
 * The message's advice is in the drawing's own terms (the PML's module, the page); a front end
 * that offers other ways (the command line's single markers) adds them by reason, in its words.
 */
public final class PrintRefusal extends IllegalArgumentException {
    public enum Reason {
        /** the box's module leaves a face no room for its marker and quiet zone */
        MODULE_TOO_LARGE_FOR_FACE,
        /** the unfolded box does not fit the page in either orientation */
        NET_TOO_LARGE_FOR_PAGE,
        /** one marker with its quiet zone does not fit the page */
        MARKER_TOO_LARGE_FOR_PAGE
    }

    private final Reason reason;

    public PrintRefusal(Reason reason, String message) {
        super(message);
        this.reason = Objects.requireNonNull(reason, "reason");
    }

    public Reason reason() { return reason; }
}
