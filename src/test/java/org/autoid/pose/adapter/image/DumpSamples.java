package org.autoid.pose.adapter.image;

import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.sim.SceneSpec;

import java.nio.file.Files;
import java.nio.file.Path;

/** Writes a few frames of every suite as PNG for eyeballing: {@code java -cp ... DumpSamples outDir}. */
public final class DumpSamples {
    public static void main(String[] args) throws Exception {
        Path dir = Path.of(args.length > 0 ? args[0] : "target/sim-samples");
        Files.createDirectories(dir);
        for (String name : SceneSuites.names()) {
            int i = 0;
            for (SceneSpec s : SceneSuites.suite(name, 3, 1)) {
                RenderedScene r = RenderedScenes.renderWithJpeg(s);
                ImageFiles.write(r.image(), dir.resolve(name + "-" + (i++) + ".png"));
                System.out.println(name + " " + i + " " + r.truth());
            }
        }
    }
}
