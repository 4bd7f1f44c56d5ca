package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.SimulatedCamera.Placement;
import org.autoid.pose.core.geometry.Pose;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.GroundTruth;
import org.junit.jupiter.api.Test;

import java.time.Duration;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Predicate;

import static org.assertj.core.api.Assertions.assertThat;

/** The simulated station in process: simulated camera + in-process BRI simulator + embedded ONS table. */
class StationSimTest {

    static <T> void await(List<T> events, Predicate<List<T>> done, Duration max) throws InterruptedException {
        long deadline = System.nanoTime() + max.toNanos();
        while (!done.test(List.copyOf(events))) {
            if (System.nanoTime() > deadline) throw new AssertionError("timed out; events: " + summary(events));
            Thread.sleep(10);
        }
    }

    static String summary(List<?> events) {
        StringBuilder sb = new StringBuilder();
        for (Object e : List.copyOf(events)) {
            String s = e.getClass().getSimpleName();
            if (e instanceof FrameEvent f && !f.results().isEmpty()) s += "(" + f.results().get(0).message() + ")";
            if (e instanceof CameraEvent c) s += "(" + c.state() + " " + c.message() + ")";
            if (e instanceof ReaderEvent r) s += "(" + r.status() + " " + r.readError() + ")";
            if (e instanceof ObjectInfoEvent o) s += "(" + o.error() + ")";
            sb.append(s).append('\n');
        }
        return sb.length() > 4000 ? sb.substring(sb.length() - 4000) : sb.toString();
    }

    static void assertMatchesTruth(PoseEvent p, GroundTruth gt) {
        assertThat(gt).as("truth of frame %d", p.frame().seq()).isNotNull();
        Pose pose = p.result().pose().estimate().pose();
        assertThat(pose.sideUp().number).isEqualTo(gt.sideUp());
        assertThat(Math.abs(pose.centre().x() - gt.pose().centre().x())).as("x error").isLessThan(0.001);
        assertThat(Math.abs(pose.centre().y() - gt.pose().centre().y())).as("y error").isLessThan(0.001);
        double dyaw = Math.abs(Pose.normalizeDeg(pose.yawDeg() - gt.pose().yawDeg() + 180) - 180);
        assertThat(dyaw).as("yaw error").isLessThan(0.5);
    }

    @Test
    void posesOfAStillBoxMatchTheRenderersTruth() throws Exception {
        try (SimulatedStation sim = SimulatedStation.paperRig(320, 240, 30)) {
            sim.place(Placement.at(Side.TOP, 0.06, 0.02, 33));
            List<StationEvent> events = new CopyOnWriteArrayList<>();
            Station st = new Station(StationConfig.builder(sim.camera(), sim.newInProcessReader(), sim.cameraParams())
                    .pollPeriod(Duration.ofMillis(50)).build());
            st.addListener(events::add);
            st.start();
            try {
                await(events, ev -> ev.stream().filter(e -> e instanceof PoseEvent).count() >= 5, Duration.ofSeconds(15));
            } finally {
                st.stop();
            }
            List<PoseEvent> poses = events.stream().filter(e -> e instanceof PoseEvent).map(e -> (PoseEvent) e).toList();
            for (PoseEvent p : poses) {
                assertMatchesTruth(p, sim.camera().truthOf(p.frame().seq()));
                assertThat(p.result().epcText()).isEqualTo("urn:epc:id:gid:95100000.12345.1");
                assertThat(p.frame().detection().markers()).isNotEmpty();
            }
            assertThat(events).anyMatch(e -> e instanceof TagArrivedEvent);
            assertThat(events).anyMatch(e -> e instanceof ObjectInfoEvent o && o.ok());
            List<FrameEvent> frames = events.stream().filter(e -> e instanceof FrameEvent).map(e -> (FrameEvent) e).toList();
            for (int i = 1; i < frames.size(); i++) assertThat(frames.get(i).frame().seq()).isGreaterThan(frames.get(i - 1).frame().seq());
            assertThat((long) frames.size()).isEqualTo(st.stats().processed());
            System.out.println("sim station: " + st.stats() + " latency " + poses.get(0).frame().timings());
        }
    }

    @Test
    void theTagFollowsTheBoxInAndOutOfTheField() throws Exception {
        try (SimulatedStation sim = SimulatedStation.paperRig(320, 240, 30)) {
            sim.place(Placement.none());
            List<StationEvent> events = new CopyOnWriteArrayList<>();
            Station st = new Station(StationConfig.builder(sim.camera(), sim.newInProcessReader(), sim.cameraParams())
                    .pollPeriod(Duration.ofMillis(40)).misses(2).build());
            st.addListener(events::add);
            st.start();
            try {
                await(events, ev -> ev.stream().anyMatch(e -> e instanceof NoTagEvent), Duration.ofSeconds(10));
                sim.place(Placement.at(Side.TOP, 0.3, 0, 0)); // on the table but outside the field
                assertThat(sim.tagInField()).isFalse();
                sim.place(Placement.at(Side.RIGHT, 0.05, -0.01, 120));
                await(events, ev -> ev.stream().anyMatch(e -> e instanceof PoseEvent), Duration.ofSeconds(10));
                sim.place(Placement.none());
                await(events, ev -> ev.stream().anyMatch(e -> e instanceof TagDepartedEvent), Duration.ofSeconds(10));
                int at = events.size();
                await(events, ev -> ev.size() > at + 3 && ev.get(ev.size() - 1) instanceof NoTagEvent, Duration.ofSeconds(10));
            } finally {
                st.stop();
            }
            PoseEvent p = events.stream().filter(e -> e instanceof PoseEvent).map(e -> (PoseEvent) e).findFirst().orElseThrow();
            assertMatchesTruth(p, sim.camera().truthOf(p.frame().seq()));
            assertThat(p.result().pose().estimate().pose().sideUp()).isEqualTo(Side.RIGHT);
        }
    }
}
