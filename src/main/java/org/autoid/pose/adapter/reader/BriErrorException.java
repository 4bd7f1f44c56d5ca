package org.autoid.pose.adapter.reader;

/** The reader answered a command with one of BRI's error replies ({@code ERR}, {@code RDERR}, ...). */
public final class BriErrorException extends ReaderException {
    private final String code;
    private final String command;

    public BriErrorException(String code, String command) {
        super("reader answered " + code + " to '" + command + "'", false);
        this.code = code;
        this.command = command;
    }

    public String code() {
        return code;
    }

    public String command() {
        return command;
    }
}
