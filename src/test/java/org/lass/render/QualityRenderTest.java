package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.lass.sampling.Policies;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;

/**
 * {@code render --quality DB}: a small render asked for 40 dB lands within half a decibel of it
 * against the full-depth render (the bound) and its own estimate's interval holds the PSNR
 * measured; a target no policy short of full depth reaches is said not to be met, and one under what
 * the cheapest setting gives is said to be exceeded; bad targets and
 * combinations are usage errors.
 */
class QualityRenderTest {
    static final RenderJob SCENE = Jobs.of("gumbo_teapot.sc");
    static final ImageSettings SIZE = Jobs.image(160, 90, 0, 2).withThreads(2);
    @TempDir
    static Path folder;
    static Path reference;

    @BeforeAll
    static void fullDepth() {
        reference = folder.resolve("full.png");
        JobRun.of(SCENE.withImage(Jobs.image(160, 90, 2, 2).withSampler("bucket"))
            .withOutputs(Jobs.writing(reference))).result();
    }

    /** {@code --quality TARGET} with Sunflow's own sampler as the base: learning in the render to the target. */
    private static RenderJob qualityJob(double target) {
        return SCENE.withImage(SIZE).withPolicy(new PolicyChoice.Stock().withQuality(target));
    }

    private static JobRun quality(double target) {
        return JobRun.of(qualityJob(target).withOutputs(Jobs.writing(folder.resolve("q" + target + ".png"))
            .withReference(reference)));
    }

    @Test
    void aTargetIsReachedWithinHalfADecibelAndItsEstimateHoldsIt() {
        JobRun run = quality(40);
        RenderResult.Quality q = run.session().learning().quality();
        assertNotNull(q, run.result().toString());
        double measured = run.error().psnr();
        assertEquals(40, measured, 0.5, run.result().toString());
        assertTrue(q.lower() <= measured && measured <= q.upper(), q + " against " + measured);
        assertEquals(40, q.target());
        assertFalse(q.waves().isEmpty(), "the buckets render in waves");
        assertFalse(q.cheapest(), "40 dB costs more than the cheapest setting here: " + q);
        // Fewer samples than refining everything: the target is met, not exceeded at full depth's price.
        assertTrue(run.result().lass().gridSamplesPerPixel() < 15, run.result().toString());
    }

    @Test
    void aTargetOutOfReachIsSaidNotToBeMet() {
        JobRun run = quality(100);
        RenderResult.Quality q = run.session().learning().quality();
        assertFalse(q.met(), q.toString());
        assertTrue(q.estimate() < 100 && run.error().psnr() < 100, q + " / " + run.error().psnr());
        // Not even the estimate reaches it (the summary's "no: the estimate is under the target").
        assertTrue(q.lower() < q.target() && q.estimate() < q.target(), q.toString());
    }

    @Test
    void aTargetUnderTheCheapestSettingsQualityIsSaidToBeExceeded() {
        JobRun run = quality(15);
        RenderResult.Quality q = run.session().learning().quality();
        assertTrue(q.cheapest() && q.met(), q.toString());
        // The cheapest setting still traces every pixel's coarse samples: far above 15 dB.
        assertTrue(run.error().psnr() > 25 && q.lower() > 25, q + " / " + run.error().psnr());
        // Every wave took the cheapest setting, so there were waves to take it.
        assertFalse(q.waves().isEmpty(), q.toString());
    }

    @ParameterizedTest
    @ValueSource(doubles = {Double.NaN, -3, 0, 100.5, Double.POSITIVE_INFINITY})
    void badTargetsAreUsageErrors(double target) {
        Path out = folder.resolve("bad.png");
        String message = JobRun.usageError(qualityJob(target).withOutputs(Jobs.writing(out)));
        assertTrue(message.contains("--quality must be a PSNR in (0, 100] dB"), message);
        assertFalse(Files.exists(out));
    }

    @Test
    void aTargetSetsTheCutoffAndNeedsALearnedPolicy() {
        RenderJob job = SCENE.withOutputs(Jobs.writing(folder.resolve("bad.png")));
        String cutoff = JobRun.usageError(job.withPolicy(new PolicyChoice.Learn(0.3, null, null, 40.0)));
        assertTrue(cutoff.contains("give --quality or --cutoff, not both"), cutoff);
        UsageException policy = assertThrows(UsageException.class,
            () -> Jobs.policy(Policies.CONTRAST).withQuality(40.0));
        assertTrue(policy.getMessage().contains("not with --policy"), policy.getMessage());
        UsageException train = assertThrows(UsageException.class,
            () -> new PolicyChoice.Train(folder.resolve("m.model"), null).withQuality(40.0));
        assertTrue(train.getMessage().contains("not with --train"), train.getMessage());
    }

}
