package org.autoid.pose.adapter.files;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.ObjectWriter;
import com.fasterxml.jackson.databind.SequenceWriter;
import com.fasterxml.jackson.dataformat.csv.CsvMapper;
import com.fasterxml.jackson.dataformat.csv.CsvSchema;

import java.io.Closeable;
import java.io.IOException;
import java.io.Writer;

/** Streams {@link PoseRecord}s as JSON lines or CSV (with a header of the same keys). Closing flushes; the target stays open. */
public final class PoseRecordWriter implements Closeable {
    public enum Format { JSONL, CSV }

    private final Writer out;
    private final Format format;
    private final ObjectWriter json;
    private final SequenceWriter csv;

    public PoseRecordWriter(Writer out, Format format) throws IOException {
        this.out = out;
        this.format = format;
        if (format == Format.CSV) {
            CsvMapper mapper = new CsvMapper();
            // The caller owns the target (it may be stdout): never close it from here.
            mapper.disable(com.fasterxml.jackson.core.JsonGenerator.Feature.AUTO_CLOSE_TARGET);
            CsvSchema schema = mapper.schemaFor(PoseRecord.class).withHeader().withNullValue("");
            this.csv = mapper.writer(schema).writeValues(out);
            this.json = null;
        } else {
            this.json = new ObjectMapper().writerFor(PoseRecord.class);
            this.csv = null;
        }
    }

    public void write(PoseRecord r) throws IOException {
        if (format == Format.CSV) csv.write(r);
        else {
            out.write(json.writeValueAsString(r));
            out.write('\n');
        }
        out.flush();
    }

    @Override
    public void close() throws IOException {
        if (csv != null) csv.close();
        out.flush();
    }
}
