package org.lass.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.render.ImageSettings;
import org.lass.testkit.ProjectDir;

/**
 * On a scene with several rays a sample the bench also sweeps Sunflow's rule with each traced point's
 * own coverage (the front without Sunflow's coverage quirk, docs/robustness.md), one row a contrast;
 * on one ray a sample it does not (the two fronts are the same). A tiny bench of the quick matrix.
 */
class OwnCoverageRowsTest {
    @TempDir
    Path out;

    private List<BenchRow> bench(String scene) throws Exception {
        BenchRunner.Config c = new BenchRunner.Config();
        c.scene = ProjectDir.resolve(scene);
        c.out = out.resolve(Path.of(scene).getFileName().toString());
        c.image = ImageSettings.SCENE.withResolution(32, 18).withAntiAliasing(0, 2).withFilter("gaussian").withThreads(2);
        c.repeats = 1;
        c.models = BenchRunner.quickMatrix(c.levelScale, c.classThreshold).subList(0, 1);
        return new BenchRunner(c, new PrintStream(PrintStream.nullOutputStream())).run();
    }

    @Test
    void severalRaysASampleAddTheRuleWithOwnCoverage() throws Exception {
        List<BenchRow> rows = bench("scenes/field/dof_samples.sc");
        List<BenchRow> own = rows.stream().filter(r -> r.method().equals(Sweeps.OWN_COVERAGE)).toList();
        List<BenchRow> sunflow = rows.stream().filter(r -> r.method().equals("sunflow-contrast")
            && !r.settings().contains("head to head")).toList();
        assertEquals(new BenchRunner.Config().contrasts.length, own.size(), own.toString());
        // The same thresholds, so the same settings text; the samples differ only where the quirk refines more.
        for (int i = 0; i < own.size(); i++) {
            assertEquals(sunflow.get(i).settings(), own.get(i).settings());
            assertTrue(own.get(i).primarySamplesPerPixel() > 0 && Double.isFinite(own.get(i).psnr()), own.get(i).toString());
        }
    }

    @Test
    void oneRayASampleAddsNone() throws Exception {
        List<BenchRow> rows = bench("scenes/gumbo_teapot.sc");
        assertTrue(rows.stream().noneMatch(r -> r.method().equals(Sweeps.OWN_COVERAGE)));
    }
}
