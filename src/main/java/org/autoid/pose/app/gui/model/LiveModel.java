package org.autoid.pose.app.gui.model;

import javafx.application.Platform;
import javafx.beans.property.DoubleProperty;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.ReadOnlyDoubleProperty;
import javafx.beans.property.ReadOnlyObjectProperty;
import javafx.beans.property.ReadOnlyStringProperty;
import javafx.beans.property.SimpleDoubleProperty;
import javafx.beans.property.SimpleLongProperty;
import javafx.beans.property.SimpleObjectProperty;
import javafx.beans.property.SimpleStringProperty;
import javafx.beans.property.StringProperty;
import javafx.beans.property.LongProperty;
import javafx.collections.FXCollections;
import javafx.collections.ObservableList;
import javafx.scene.image.Image;
import javafx.scene.image.PixelFormat;
import javafx.scene.image.WritableImage;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.image.RgbU8;

import java.util.List;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;

/**
 * The window's observable state. Feeds call the {@link FrameSink} methods from their own threads;
 * each call only stores the latest value and, if no update is pending, schedules one
 * {@code Platform.runLater}. So there is at most one pending FX-thread update at any time, a
 * slow FX thread skips frames instead of queueing them, and properties only change on the FX thread.
 */
public final class LiveModel implements FrameSink {
    private static final Object CLEAR = new Object();

    private final AtomicBoolean scheduled = new AtomicBoolean();
    private final AtomicReference<FrameResult> pendingFrame = new AtomicReference<>();
    private final AtomicReference<String> pendingCamera = new AtomicReference<>();
    private final AtomicReference<String> pendingReader = new AtomicReference<>();
    private final AtomicReference<List<String>> pendingField = new AtomicReference<>();
    private final AtomicReference<ObjectInfo> pendingInfo = new AtomicReference<>();
    private final AtomicReference<Object> pendingError = new AtomicReference<>();

    private final ObjectProperty<FrameResult> frameResult = new SimpleObjectProperty<>(this, "frameResult");
    private final ObjectProperty<Image> frameImage = new SimpleObjectProperty<>(this, "frameImage");
    private final ObjectProperty<DetectionResult> detection = new SimpleObjectProperty<>(this, "detection");
    private final ObjectProperty<FramePose> framePose = new SimpleObjectProperty<>(this, "framePose");
    private final ObjectProperty<ObjectInfo> objectInfo = new SimpleObjectProperty<>(this, "objectInfo");
    private final ObservableList<String> readerField = FXCollections.observableArrayList();
    /** (issue 13) the latest frame's tags with their track and binding (Tracks panel). */
    private final ObservableList<TrackRow> tracks = FXCollections.observableArrayList();
    private final ObjectProperty<List<FrameResult.StageTime>> stageTimes = new SimpleObjectProperty<>(this, "stageTimes", List.of());
    private final DoubleProperty framesPerSecond = new SimpleDoubleProperty(this, "framesPerSecond");
    private final StringProperty cameraState = new SimpleStringProperty(this, "cameraState", "camera: none");
    private final StringProperty readerState = new SimpleStringProperty(this, "readerState", "reader: none");
    private final StringProperty error = new SimpleStringProperty(this, "error");
    private final LongProperty framesShown = new SimpleLongProperty(this, "framesShown");
    private final java.util.concurrent.atomic.AtomicLong framesAccepted = new java.util.concurrent.atomic.AtomicLong();

    private WritableImage image; // reused while the frame size stays the same
    private long fpsWindowStart;
    private int fpsWindowFrames;

    // ---- FrameSink: any thread ----

    @Override public void accept(FrameResult result) { framesAccepted.incrementAndGet(); pendingFrame.set(result); schedule(); }
    @Override public void cameraState(String state) { pendingCamera.set(state); schedule(); }
    @Override public void readerState(String state) { pendingReader.set(state); schedule(); }
    @Override public void readerField(List<String> epcs) { pendingField.set(List.copyOf(epcs)); schedule(); }
    @Override public void objectInfo(ObjectInfo info) { pendingInfo.set(info); schedule(); }
    @Override public void error(String message) { pendingError.set(message == null ? CLEAR : message); schedule(); }

    /** Frames handed to {@link #accept} so far (any thread). */
    public long framesAccepted() { return framesAccepted.get(); }

    private void schedule() {
        if (scheduled.compareAndSet(false, true)) Platform.runLater(this::drain);
    }

    /** FX thread: applies the latest pending values. */
    private void drain() {
        scheduled.set(false); // values posted from now on schedule a new update
        String cam = pendingCamera.getAndSet(null);
        if (cam != null) cameraState.set(cam);
        String rd = pendingReader.getAndSet(null);
        if (rd != null) readerState.set(rd);
        List<String> field = pendingField.getAndSet(null);
        if (field != null) readerField.setAll(field);
        ObjectInfo info = pendingInfo.getAndSet(null);
        if (info != null) objectInfo.set(info);
        Object err = pendingError.getAndSet(null);
        if (err != null) error.set(err == CLEAR ? null : (String) err);
        FrameResult fr = pendingFrame.getAndSet(null);
        if (fr != null) show(fr);
    }

    private void show(FrameResult fr) {
        RgbU8 f = fr.frame();
        if (image == null || (int) image.getWidth() != f.width || (int) image.getHeight() != f.height) {
            image = new WritableImage(f.width, f.height);
        }
        // One bulk write of the packed RGB rows: no per-pixel calls.
        image.getPixelWriter().setPixels(0, 0, f.width, f.height, PixelFormat.getByteRgbInstance(), f.data, f.offset, f.stride);
        detection.set(fr.detection());
        framePose.set(fr.pose());
        stageTimes.set(fr.timings());
        frameImage.set(image); // the same image object while the size stays: its pixels changed in place
        setTracks(fr);
        frameResult.set(fr);
        framesShown.set(framesShown.get() + 1);
        long now = System.nanoTime();
        if (fpsWindowStart == 0) fpsWindowStart = now;
        fpsWindowFrames++;
        if (now - fpsWindowStart >= 500_000_000L) {
            framesPerSecond.set(fpsWindowFrames * 1e9 / (now - fpsWindowStart));
            fpsWindowStart = now;
            fpsWindowFrames = 0;
        }
    }

    /** Rows for the frame's tags; a frame of the renderer-only feed (no station) keeps no rows. */
    private void setTracks(FrameResult fr) {
        List<TrackRow> rows = new java.util.ArrayList<>(fr.tags().size());
        for (var t : fr.tags()) rows.add(TrackRow.of(t));
        if (!rows.equals(tracks)) tracks.setAll(rows);
    }

    // ---- observable state: read and observe on the FX thread ----

    public ReadOnlyObjectProperty<FrameResult> frameResultProperty() { return frameResult; }
    public ReadOnlyObjectProperty<Image> frameImageProperty() { return frameImage; }
    public ReadOnlyObjectProperty<DetectionResult> detectionProperty() { return detection; }
    public ReadOnlyObjectProperty<FramePose> framePoseProperty() { return framePose; }
    public ReadOnlyObjectProperty<ObjectInfo> objectInfoProperty() { return objectInfo; }
    public ObservableList<String> readerField() { return FXCollections.unmodifiableObservableList(readerField); }
    public ObservableList<TrackRow> tracks() { return FXCollections.unmodifiableObservableList(tracks); }
    public ReadOnlyObjectProperty<List<FrameResult.StageTime>> stageTimesProperty() { return stageTimes; }
    public ReadOnlyDoubleProperty framesPerSecondProperty() { return framesPerSecond; }
    public ReadOnlyStringProperty cameraStateProperty() { return cameraState; }
    public ReadOnlyStringProperty readerStateProperty() { return readerState; }
    public ReadOnlyStringProperty errorProperty() { return error; }
    public LongProperty framesShownProperty() { return framesShown; }

    public FrameResult getFrameResult() { return frameResult.get(); }
    public FramePose getFramePose() { return framePose.get(); }
    public ObjectInfo getObjectInfo() { return objectInfo.get(); }
    public String getError() { return error.get(); }
    public String getCameraState() { return cameraState.get(); }
}
