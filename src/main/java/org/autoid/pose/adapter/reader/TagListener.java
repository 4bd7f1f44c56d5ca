package org.autoid.pose.adapter.reader;

/** Receives tags the reader reports on its own ({@code EVT:TAG ...} lines). */
@FunctionalInterface
public interface TagListener {
    void onTag(TagRead tag);
}
