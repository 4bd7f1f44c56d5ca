package org.autoid.pose.core.autoid;

/** An EPC text (hex or URI) that is not a valid encoding; the message names the problem and the input. */
public final class EpcFormatException extends IllegalArgumentException {
    private final String input;

    public EpcFormatException(String problem, String input) {
        super(problem + ": '" + input + "'");
        this.input = input;
    }

    /** The text that failed to parse. */
    public String input() { return input; }
}
