package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.render.ImageSettings;
import org.lass.render.Outputs;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.sampling.Policies;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;

/**
 * A model learned at half the size renders the full size: fewer samples than full depth, a PSNR
 * above a measured bound, and the same decisions with one and two threads; and the reuse study's
 * curve readers interpolate as they say.
 */
class ReuseTest {
    static final RenderJob GUMBO = Jobs.of("gumbo_teapot.sc");
    static final ImageSettings AA = Jobs.quiet().withAntiAliasing(0, 2).withFilter("gaussian").withBucket(16, "hilbert");

    @TempDir
    Path folder;

    @Test
    void aModelFromHalfTheSizeRendersTheFullSize() {
        Path model = folder.resolve("half.model");
        JobRun.of(GUMBO.withImage(AA.withResolution(64, 36)).withPolicy(new PolicyChoice.Learn(null, 0.25, null))
            .withOutputs(new Outputs(null, null, null, model, null))).result();
        Path full = folder.resolve("full.png");
        JobRun fullRun = JobRun.of(GUMBO.withImage(AA.withResolution(128, 72)).withPolicy(Jobs.policy(Policies.FULL))
            .withOutputs(Jobs.writing(full)));
        JobRun reused = JobRun.of(GUMBO.withImage(AA.withResolution(128, 72))
            .withPolicy(new PolicyChoice.Learned(model, null, null)).withOutputs(Outputs.NONE.withReference(full)));
        // Measured (cutoff matched on held-out buckets at 64x36): 7.368 of 21.102 samples per pixel (0.35) at
        // 40.45 dB.
        reused.assertFewerSamplesAtPsnr("ReuseTest", fullRun, 0.5, 39);
    }

    @Test
    void curvesAreReadByLinearInterpolationInsideTheirRangeOnly() {
        List<ReuseStudy.Point> curve = List.of(new ReuseStudy.Point(4, 40), new ReuseStudy.Point(8, 44),
            new ReuseStudy.Point(6, 43));
        assertEquals(5, ReuseStudy.samplesAt(curve, 41.5), 1e-12);
        assertEquals(7, ReuseStudy.samplesAt(curve, 43.5), 1e-12);
        assertTrue(Double.isNaN(ReuseStudy.samplesAt(curve, 45)));
        assertEquals(41.5, ReuseStudy.psnrAt(curve, 5), 1e-12);
        assertTrue(Double.isNaN(ReuseStudy.psnrAt(curve, 3)));
    }
}
