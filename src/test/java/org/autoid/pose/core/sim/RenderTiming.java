package org.autoid.pose.core.sim;

import org.autoid.pose.core.geometry.CameraParams;

import java.util.List;

/**
 * Prints mean render times (not a test: no timing assertions). Run after {@code mvn test-compile}:
 * {@code java -cp target/classes:target/test-classes org.autoid.pose.core.sim.RenderTiming}
 */
public final class RenderTiming {
    public static void main(String[] args) {
        time("320x240 nominal suite", SceneSuites.suite("nominal", 400, 7));
        time("320x240 defaults (no degradations)", List.of(SceneSpec.builder().build()));
        time("640x480 vga suite", SceneSuites.suite("vga", 200, 7));
        time("640x480 defaults (no degradations)", List.of(SceneSpec.builder().camera(CameraParams.paperRig().withSize(640, 480)).build()));
        for (String s : SceneSuites.names()) time("suite " + s, SceneSuites.suite(s, 150, 3));
    }

    static void time(String name, List<SceneSpec> specs) {
        int reps = Math.max(1, 300 / specs.size());
        for (int warm = 0; warm < 2; warm++) for (SceneSpec s : specs) for (int r = 0; r < reps; r++) SceneRenderer.render(s);
        // Thread CPU time as well as wall time: on a shared machine the wall time includes waiting for a core.
        var mx = java.lang.management.ManagementFactory.getThreadMXBean();
        long t0 = System.nanoTime(), c0 = mx.getCurrentThreadCpuTime();
        int n = 0;
        for (SceneSpec s : specs) for (int r = 0; r < reps; r++) { SceneRenderer.render(s); n++; }
        double ms = (System.nanoTime() - t0) / 1e6 / n, cpu = (mx.getCurrentThreadCpuTime() - c0) / 1e6 / n;
        System.out.printf("%-40s wall %7.2f ms/frame  cpu %7.2f ms/frame (%d frames)%n", name, ms, cpu, n);
    }
}
