package org.autoid.pose.app.cli.config;

/** A {@code --config} file that cannot be used; the message names the file and what is wrong in it. */
public final class ConfigException extends Exception {
    public ConfigException(String message) {
        super(message);
    }
}
