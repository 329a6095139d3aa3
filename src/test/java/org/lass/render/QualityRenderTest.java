package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.lass.testkit.Args.concat;

import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.lass.testkit.CliRun;
import org.lass.testkit.ProjectDir;

/**
 * {@code render --quality DB}: a small render asked for 40 dB lands within half a decibel of it
 * against the full-depth render (the bound) and its own estimate's interval holds the PSNR
 * measured; a target no policy short of full depth reaches is said not to be met, and one under what
 * the cheapest setting gives is said to be exceeded; bad targets and
 * combinations are usage errors.
 */
class QualityRenderTest {
    static final String SCENE = ProjectDir.resolve("scenes/gumbo_teapot.sc").toString();
    static final String[] SIZE = {"-resolution", "160", "90", "-aa", "0", "2", "-threads", "2", "-v", "0"};
    @TempDir
    static Path folder;
    static Path reference;

    @BeforeAll
    static void fullDepth() {
        reference = folder.resolve("full.png");
        CliRun.of(concat(new String[] {"render", SCENE, "-resolution", "160", "90", "-aa", "2", "2", "-sampler", "bucket",
            "-v", "0", "-o", reference.toString()})).ok();
    }

    private static CliRun quality(String target) {
        return CliRun.of(concat(new String[] {"render", SCENE, "--quality", target, "--reference", reference.toString(),
            "-o", folder.resolve("q" + target + ".png").toString()}, SIZE)).ok();
    }

    @Test
    void aTargetIsReachedWithinHalfADecibelAndItsEstimateHoldsIt() {
        CliRun run = quality("40");
        RenderResult.Quality q = run.session().learning().quality();
        assertNotNull(q, run.out());
        double measured = run.error().psnr();
        assertEquals(40, measured, 0.5, run.out());
        assertTrue(q.lower() <= measured && measured <= q.upper(), q + " against " + measured);
        assertEquals(40, q.target());
        assertFalse(q.waves().isEmpty(), "the buckets render in waves");
        assertFalse(q.cheapest(), "40 dB costs more than the cheapest setting here: " + q);
        // Fewer samples than refining everything: the target is met, not exceeded at full depth's price.
        assertTrue(run.result().lass().gridSamplesPerPixel() < 15, run.out());
    }

    @Test
    void aTargetOutOfReachIsSaidNotToBeMet() {
        CliRun run = quality("100");
        RenderResult.Quality q = run.session().learning().quality();
        assertFalse(q.met(), q.toString());
        assertTrue(q.estimate() < 100 && run.error().psnr() < 100, q + " / " + run.error().psnr());
        // Not even the estimate reaches it (the summary's "no: the estimate is under the target").
        assertTrue(q.lower() < q.target() && q.estimate() < q.target(), q.toString());
    }

    @Test
    void aTargetUnderTheCheapestSettingsQualityIsSaidToBeExceeded() {
        CliRun run = quality("15");
        RenderResult.Quality q = run.session().learning().quality();
        assertTrue(q.cheapest() && q.met(), q.toString());
        // The cheapest setting still traces every pixel's coarse samples: far above 15 dB.
        assertTrue(run.error().psnr() > 25 && q.lower() > 25, q + " / " + run.error().psnr());
        // Every wave took the cheapest setting, so there were waves to take it.
        assertFalse(q.waves().isEmpty(), q.toString());
    }

    @ParameterizedTest
    @ValueSource(strings = {"NaN", "-3", "0", "100.5", "Infinity"})
    void badTargetsAreUsageErrors(String target) {
        CliRun run = CliRun.of("render", SCENE, "--quality", target, "-o", folder.resolve("bad.png").toString());
        assertEquals(2, run.code(), run.err());
        assertTrue(run.errorLine().contains("--quality must be a PSNR in (0, 100] dB"), run.err());
    }

    @Test
    void aTargetSetsTheCutoffAndNeedsALearnedPolicy() {
        String out = folder.resolve("bad.png").toString();
        assertTrue(CliRun.of("render", SCENE, "--quality", "40", "--cutoff", "0.3", "-o", out).errorLine()
            .contains("give --quality or --cutoff, not both"));
        assertTrue(CliRun.of("render", SCENE, "--quality", "40", "--policy", "contrast", "-o", out).errorLine()
            .contains("not with --policy"));
        assertTrue(CliRun.of("render", SCENE, "--quality", "40", "--train", folder.resolve("m.model").toString(), "-o",
            out).errorLine().contains("not with --train"));
    }

}
