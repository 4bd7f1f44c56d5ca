package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.CameraCredentials;
import org.autoid.pose.adapter.camera.CameraUrl;
import org.autoid.pose.adapter.camera.FolderFrameSource;
import org.autoid.pose.adapter.camera.FrameSource;
import org.autoid.pose.adapter.camera.FrameSourceException;
import org.autoid.pose.adapter.camera.GstFrameSource;
import org.autoid.pose.adapter.camera.MjpegFrameSource;
import org.autoid.pose.adapter.camera.SimulatedCamera.Placement;
import org.autoid.pose.adapter.camera.WebcamFrameSource;
import org.autoid.pose.core.geometry.CameraParams;

import java.io.IOException;
import java.net.URI;
import java.nio.file.Path;
import java.util.Objects;
import java.util.function.DoubleFunction;

/**
 * Where a station's frames come from (paper §5.2 step 3). Each kind is one record; a new kind
 * of camera is one more record with its own {@link #open}. The simulated rig is opened by the
 * {@link StationBuilder} itself, because it shares its scene with the simulated reader.
 */
public interface CameraChoice {
    /**
     * Opens the source; anything else it needs to live goes to {@code owned}.
     *
     * @throws IOException          a folder that cannot be read or holds no frames
     * @throws FrameSourceException a device that cannot be opened
     */
    FrameSource open(Owned owned) throws IOException, FrameSourceException;

    /** The simulated rig: the paper's rig at {@code width}×{@code height}, the box animated by {@link SimulatedStation#defaultAnimation}. */
    static SimulatedRig simulatedRig(int width, int height, double fps) {
        return new SimulatedRig(width, height, fps, null, AntennaField.DEFAULT, Placement.none(),
                SimulatedStation.defaultAnimation(AntennaField.DEFAULT));
    }

    /**
     * A {@link SimulatedStation}: a rendered scene seen by a simulated camera and shared with the
     * simulated reader (when the reader is {@link ReaderChoice.Simulator}: its EPC is the box's).
     *
     * @param width     frame width (ignored when {@code camera} is given)
     * @param height    frame height (ignored when {@code camera} is given)
     * @param fps       frames rendered per second
     * @param camera    the camera the scene is rendered through; null: the paper's rig at width×height
     * @param field     the reader's antenna field on the table
     * @param initial   the box's first placement
     * @param animation the box's placement over time, or null to leave it where it is placed
     */
    record SimulatedRig(int width, int height, double fps, CameraParams camera, AntennaField field, Placement initial,
                        DoubleFunction<Placement> animation) implements CameraChoice {
        public SimulatedRig {
            Objects.requireNonNull(field, "field");
            Objects.requireNonNull(initial, "initial");
        }

        public SimulatedRig withCamera(CameraParams c) {
            return new SimulatedRig(width, height, fps, c, field, initial, animation);
        }

        /** The box starts at {@code p} in {@code f} and stays where it is placed (the window's table view moves it). */
        public SimulatedRig placed(AntennaField f, Placement p) {
            return new SimulatedRig(width, height, fps, camera, f, p, null);
        }

        /** Opened by {@link StationBuilder#build()} with the reader's EPC; this opens the rig alone, with the sample box. */
        @Override
        public FrameSource open(Owned owned) {
            return owned.add(station(SimulatedStation.SAMPLE_EPC_HEX)).camera();
        }

        SimulatedStation station(String epcHex) {
            var scene = SimulatedStation.scene(width, height, 2);
            if (camera != null) scene = scene.toBuilder().camera(camera).build();
            SimulatedStation s = new SimulatedStation(scene, fps, field, epcHex, initial);
            if (animation != null) s.animate(animation);
            return s;
        }
    }

    /**
     * A {@link SimulatedTable}: several boxes on the simulated table ({@link org.autoid.pose.core.sim.TableScript#demo}),
     * read by the simulated reader on the antennas whose zones hold them (issue 13). Opened by the
     * {@link StationBuilder} like the rig, because it shares its scene with the simulated reader.
     *
     * @param camera  the camera the scene is rendered through; null: the paper's rig at width×height
     * @param script  the boxes: how many, the same class or not
     * @param zones   the antennas' zones (none: one antenna reads the whole table)
     */
    record SimulatedTableRig(int width, int height, double fps, CameraParams camera, org.autoid.pose.core.sim.TableScript.Options script,
                             org.autoid.pose.core.track.AntennaZones zones) implements CameraChoice, TableRig {
        public SimulatedTableRig {
            Objects.requireNonNull(script, "script");
            Objects.requireNonNull(zones, "zones");
        }

        @Override
        public FrameSource open(Owned owned) {
            return owned.add(table()).camera();
        }

        @Override
        public SimulatedTable table() {
            var scene = TableRig.scene(width, height, camera);
            var s = org.autoid.pose.core.sim.TableScript.demo(script, scene.camera().heightM());
            return new SimulatedTable(scene, s, zones, fps);
        }
    }

    /** (issue 13) A simulated table the {@link StationBuilder} opens with its reader: the scripted one or the one placed by hand. */
    interface TableRig {
        SimulatedTable table();

        /** The table's scene: the paper's rig at width×height, seen through {@code camera} when one is given. */
        static org.autoid.pose.core.sim.SceneSpec scene(int width, int height, CameraParams camera) {
            var scene = SimulatedStation.scene(width, height, 2);
            return camera == null ? scene : scene.toBuilder().camera(camera).build();
        }
    }

    /**
     * (issue 13, the window) A {@link SimulatedTable} of boxes placed by hand: the window adds, removes,
     * drags and turns them ({@link HandPlacedTable}), the simulated reader reads each on the antennas
     * whose zones hold it, as on the scripted table.
     *
     * @param camera the camera the scene is rendered through; null: the paper's rig at width×height
     */
    record PlacedTableRig(int width, int height, double fps, CameraParams camera, HandPlacedTable boxes,
                          org.autoid.pose.core.track.AntennaZones zones) implements CameraChoice, TableRig {
        public PlacedTableRig {
            Objects.requireNonNull(boxes, "boxes");
            Objects.requireNonNull(zones, "zones");
        }

        @Override
        public FrameSource open(Owned owned) {
            return owned.add(table()).camera();
        }

        @Override
        public SimulatedTable table() {
            return new SimulatedTable(TableRig.scene(width, height, camera), boxes, zones, fps);
        }
    }

    /** Image files: a folder in name order (or one file) at {@code fps}, looping or played once. */
    record Folder(Path dir, double fps, boolean loop) implements CameraChoice {
        public Folder {
            Objects.requireNonNull(dir, "dir");
        }

        @Override
        public FrameSource open(Owned owned) throws IOException {
            return FolderFrameSource.of(dir, fps, loop);
        }
    }

    /** An MJPEG stream over HTTP (multipart/x-mixed-replace); credentials from the URL's user-info or the environment. */
    record Mjpeg(URI url) implements CameraChoice {
        public Mjpeg {
            Objects.requireNonNull(url, "url");
        }

        @Override
        public FrameSource open(Owned owned) {
            return new MjpegFrameSource(url);
        }

        @Override
        public String toString() {
            return "Mjpeg[" + CameraCredentials.withoutUserInfo(url) + "]"; // never the password
        }
    }

    /**
     * An IP camera by its URL (issue 20): {@code http(s)://} MJPEG, {@code rtsp(s)://} H.264/H.265/MJPEG
     * through GStreamer ({@link CameraUrl}); credentials from the URL's user-info, the {@code credentials}
     * file (mode 0600; may be null) or {@code POSE_CAMERA_USERNAME}/{@code POSE_CAMERA_PASSWORD}.
     *
     * @param transport RTSP over TCP or UDP (ignored for MJPEG)
     */
    record Url(URI url, Path credentials, GstFrameSource.Transport transport) implements CameraChoice {
        public Url {
            Objects.requireNonNull(url, "url");
            Objects.requireNonNull(transport, "transport");
        }

        /** @throws IllegalArgumentException another scheme, or a credentials file that is unreadable, malformed or readable by others */
        @Override
        public FrameSource open(Owned owned) {
            return CameraUrl.open(url, credentials, transport);
        }

        @Override
        public String toString() {
            return "Url[" + CameraCredentials.withoutUserInfo(url) + ", " + transport + "]"; // never the password
        }
    }

    /** Any GStreamer pipeline giving the frames; the station's sink is appended unless the text names it ({@link GstFrameSource#pipeline}). */
    record Pipeline(String pipeline) implements CameraChoice {
        public Pipeline {
            Objects.requireNonNull(pipeline, "pipeline");
            if (pipeline.isBlank()) throw new IllegalArgumentException("empty camera pipeline");
        }

        @Override
        public FrameSource open(Owned owned) {
            return GstFrameSource.pipeline(pipeline);
        }
    }

    /** Webcam {@code device} (webcam-capture) at {@code width}×{@code height}. */
    record Webcam(int device, int width, int height) implements CameraChoice {
        @Override
        public FrameSource open(Owned owned) throws FrameSourceException {
            return WebcamFrameSource.open(device, width, height);
        }
    }
}
