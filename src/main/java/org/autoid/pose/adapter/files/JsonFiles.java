package org.autoid.pose.adapter.files;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/** What the small JSON files (camera, antenna zones) share: reading the text and finding the top-level object, errors naming the source. */
final class JsonFiles {
    static final ObjectMapper JSON = new ObjectMapper();

    private JsonFiles() {}

    /** The file's text; {@code what} names the kind of file in the error ({@code "camera file"}). */
    static String read(Path file, String what) throws IOException {
        try {
            return Files.readString(file);
        } catch (IOException e) {
            throw new IOException(file + ": cannot read " + what + " (" + e.getMessage() + ")", e);
        }
    }

    /** The top-level JSON object of {@code json}; not JSON, or not an object: {@code source: notAnObject}. */
    static JsonNode object(String json, String source, String notAnObject) throws IOException {
        JsonNode root;
        try {
            root = JSON.readTree(json);
        } catch (JsonProcessingException e) {
            throw new IOException(source + ": not valid JSON (" + e.getOriginalMessage() + ")", e);
        }
        if (root == null || !root.isObject()) throw new IOException(source + ": " + notAnObject);
        return root;
    }
}
