package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.learning.FrameCarry;
import org.lass.sampling.QualityProbes;
import org.lass.testkit.ProjectDir;

/**
 * A model is paid once: with {@code -anim} and {@code --quality} or {@code --learn}, the first frame
 * learns and every later frame renders with what it learned, tracing no full-depth patch unless the
 * probes of the frame before showed the carried patches misjudge it; the frames still meet their
 * target. Typed jobs and results, a small turntable (64x36, 16-pixel buckets, 4 frames).
 */
class FrameReuseTest {
    static final Path TURNTABLE = ProjectDir.resolve("scenes/turntable.java");
    static final ImageSettings SMALL = ImageSettings.SCENE.withResolution(64, 36).withAntiAliasing(0, 2)
        .withBucket(16, "hilbert").withThreads(2).withVerbosity(0);
    static final RenderJob.Frames FRAMES = new RenderJob.Frames(1, 4);
    static final PrintStream NOWHERE = new PrintStream(PrintStream.nullOutputStream());
    static final double TARGET = 45;

    @TempDir
    static Path folder;
    static Path reference;

    @BeforeAll
    static void referenceFrames() {
        reference = folder.resolve("ref.#.png");
        RenderJob.of(TURNTABLE).withFrames(FRAMES).withImage(SMALL.withAntiAliasing(2, 2).withSampler("bucket"))
            .withPolicy(new PolicyChoice.Stock()).withOutputs(Outputs.NONE.withImage(reference)).run(NOWHERE, NOWHERE);
    }

    private static List<RenderResult> frames(PolicyChoice policy) {
        List<RenderResult> results = RenderJob.of(TURNTABLE).withFrames(FRAMES).withImage(SMALL).withPolicy(policy)
            .withOutputs(Outputs.NONE.withReference(reference)).run(NOWHERE, NOWHERE);
        assertEquals(4, results.size());
        return results;
    }

    @Test
    void laterFramesToAQualityTraceNoFullDepthPatchUnlessTheirProbesCallForIt() {
        List<RenderResult> results = frames(new PolicyChoice.Learn(null, null, null, TARGET));
        RenderResult.Learning first = results.get(0).lass().learning();
        assertTrue(first.patches().count() > 0, "the first frame learns on full-depth patches");
        assertNotNull(first.training());
        assertNull(first.reuse());
        for (int k = 1; k < results.size(); k++) {
            RenderResult frame = results.get(k);
            RenderResult.Learning l = frame.lass().learning();
            String what = "frame " + (k + 1) + ": " + frame.lass().policy() + " " + l;
            assertNotNull(l.reuse(), what);
            assertNull(l.training(), "no training after the first frame: " + what);
            RenderResult.Learning previous = results.get(k - 1).lass().learning();
            boolean called = (previous.reuse() != null && previous.reuse().misjudged())
                || previous.quality().policy().startsWith("full depth");
            assertEquals(called, l.reuse().rematched(), what);
            if (called) {
                assertTrue(l.reuse().patchSamplesPerPixel() > 0, what);
            } else {
                assertEquals(0, l.patches().count(), what);
                assertEquals(0.0, l.reuse().patchSamplesPerPixel(), what);
                assertFalse(Double.isNaN(l.reuse().endRatio()), what);
            }
            assertNotNull(l.quality(), what);
        }
        for (RenderResult frame : results) {
            RenderResult.Quality q = frame.lass().learning().quality();
            double psnr = frame.reference().error().psnr();
            String what = "frame " + frame.frame().frame() + ": " + psnr + " dB, estimate " + q;
            // The promise of --quality, at its margin: the image at the target or above it.
            assertTrue(psnr >= TARGET - 0.5, what);
            // The probes the next frame's decision rests on say where the image is.
            assertTrue(psnr >= q.lower() - 0.5 && psnr <= q.upper() + 0.5, what);
        }
    }

    @Test
    void aFrameTheCarriedPatchesMisjudgeSendsTheNextBackToFullDepthReferences() throws Exception {
        // Frame 1 sees only the sky: its patches predict no error at any setting. Frames 2 and 3 see the
        // set, so frame 2, aimed by that prediction, lands plainly under the target; frame 3 matches on
        // patches of its own.
        Path script = folder.resolve("sky-then-set.java");
        java.nio.file.Files.writeString(script, String.join("\n",
            "public void build() {",
            "    Point3 eye = new Point3(0.4f, -11.5f, 3.9f);",
            "    Point3 target = currentFrame() == 1 ? new Point3(0.4f, 0f, 40f) : new Point3(0.2f, 0f, 0.8f);",
            "    parameter(\"transform\", Matrix4.lookAt(eye, target, new Vector3(0, 0, 1)));",
            "    parameter(\"fov\", 38f);",
            "    parameter(\"aspect\", 1.7778f);",
            "    camera(\"view\", \"pinhole\");",
            "    parameter(\"camera\", \"view\");",
            "    options(DEFAULT_OPTIONS);",
            "    include(\"" + ProjectDir.resolve("scenes/gumbo_part.sc").toString().replace("\\", "/") + "\");",
            "}", ""));
        List<RenderResult> results = RenderJob.of(script).withFrames(new RenderJob.Frames(1, 3)).withImage(SMALL)
            .withPolicy(new PolicyChoice.Learn(null, null, null, TARGET)).run(NOWHERE, NOWHERE);
        assertEquals(3, results.size());
        RenderResult.Learning second = results.get(1).lass().learning();
        RenderResult.Learning third = results.get(2).lass().learning();
        assertEquals(0, second.patches().count(), second.toString());
        assertTrue(second.reuse().misjudged(), second.quality().toString());
        assertTrue(third.reuse().rematched(), third.toString());
        assertTrue(third.reuse().patchSamplesPerPixel() > 0, third.toString());
        assertTrue(third.patches().count() > 0, third.toString());
        assertNull(third.training(), "a re-match trains nothing");
    }

    @Test
    void laterFramesOfALearningRenderAtTheFirstFramesCutoffWithoutPatches() {
        List<RenderResult> results = frames(new PolicyChoice.Learn(null, 0.25, null));
        RenderResult.Session first = results.get(0).lass();
        assertEquals(RenderResult.Outcome.LEARNED, first.learning().outcome(), first.toString());
        assertTrue(first.learning().patches().count() > 0);
        for (RenderResult frame : results.subList(1, results.size())) {
            RenderResult.Session s = frame.lass();
            assertEquals("learned (model of frame 1), cutoff of frame 1", s.policy());
            assertEquals(first.cutoff(), s.cutoff());
            assertEquals(0, s.learning().patches().count(), s.toString());
            assertNull(s.learning().training());
            assertEquals(new RenderResult.Reuse(1, false, 0, Double.NaN, Double.NaN, false), s.learning().reuse());
        }
    }

    @Test
    void probesMisjudgeAFrameWhenTheTargetIsFartherOutsideTheirIntervalThanItsWidthOrTheRatioIsOff() {
        // An interval 44.5 to 45.5 dB: one decibel wide.
        QualityProbes.Estimate e = new QualityProbes.Estimate(45, 44.5, 45.5, 0.9, 1000);
        assertFalse(FrameCarry.misjudges(e, 45, false, 1), "inside");
        assertFalse(FrameCarry.misjudges(e, 46.4, false, 1), "above the interval by less than its width");
        assertTrue(FrameCarry.misjudges(e, 46.6, false, 1), "the image plainly under the target");
        assertFalse(FrameCarry.misjudges(e, 43.6, false, 1), "below the interval by less than its width");
        assertTrue(FrameCarry.misjudges(e, 43.4, false, 1), "the image plainly over the target: samples wasted");
        assertFalse(FrameCarry.misjudges(e, 43.4, true, 1), "over it at the family's cheapest: nothing to save");
        assertTrue(FrameCarry.misjudges(e, 46.6, true, 1), "under it is misjudged whatever the waves took");
        assertTrue(FrameCarry.misjudges(e, 45, false, 4.5), "inside, but the error 4.5 times the prediction");
        assertTrue(FrameCarry.misjudges(e, 45, true, 0.2), "inside, but a fifth of the prediction");
        assertTrue(FrameCarry.misjudges(e, 45, false, Double.POSITIVE_INFINITY), "an error where none was predicted");
        assertFalse(FrameCarry.misjudges(e, 45, false, 3.5), "within four times the prediction");
        assertFalse(FrameCarry.misjudges(e, 45, false, Double.NaN), "nothing predicted, nothing measured");
        QualityProbes.Estimate exact = new QualityProbes.Estimate(60, 60, Double.POSITIVE_INFINITY, 0.9, 1000);
        assertFalse(FrameCarry.misjudges(exact, 45, false, 1), "an interval without an upper end says nothing");
    }
}
