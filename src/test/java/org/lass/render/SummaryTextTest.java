package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.util.List;

import org.junit.jupiter.api.Test;
import org.lass.metrics.ErrorReport;
import org.lass.scene.RenderSummary;

/**
 * The wording of the summary {@code lass render} and {@code lass spark} print: labels, their order
 * and padding, number formats and the sentences, checked here once on hand-built {@link RenderResult}s
 * turned into text by {@link SummaryText}. The tests of rendering assert on the typed result and
 * that what was printed is {@code SummaryText.of(result)}; they do not read figures back out of
 * the text.
 */
class SummaryTextTest {
    private static final RenderResult.Samples STOCK_SAMPLES = new RenderResult.Samples(1.5, 1152, 0, 0, 0, 0, 1152);

    /** A render by Sunflow's own sampler: no lass session, no reference. */
    static RenderResult stock() {
        return new RenderResult(null, "scenes/edges.sc", 32, 24, "bucket", 0, 1, "box", STOCK_SAMPLES, 250_000_000L,
            null, null, RenderResult.Files.NONE.withImage("edges.png"));
    }

    /** A learning render to a PSNR: lass's session with the quality lines and no other learning phase. */
    static RenderResult quality(RenderResult.Quality quality) {
        RenderResult.Learning learning = new RenderResult.Learning(RenderResult.Outcome.LEARNED, 0.1f, null, null, null,
            null, false, 0, null, null, quality);
        RenderResult.Session session = new RenderResult.Session("learned in the render", "compiled J48 (41 nodes)", 0.35,
            null, 3.2, learning, List.of(new RenderResult.Level(0, 10, 20)), 0, 2, 0.01, 0, false, 0, null, null);
        return new RenderResult(null, "scenes/gumbo_teapot.sc", 160, 90, "lass", 0, 2, "gaussian", STOCK_SAMPLES,
            1_000_000_000L, session, null, RenderResult.Files.NONE);
    }

    private static List<String> lines(RenderResult result) {
        return SummaryText.of(result).format().lines().toList();
    }

    @Test
    void aStockRendersSummaryNamesItsImageRaysAndTime() {
        assertEquals(String.join(System.lineSeparator(),
            "scene:                 scenes/edges.sc",
            "resolution:            32x24",
            "sampler:               bucket",
            "aa min/max:            0 1",
            "filter:                box",
            "primary samples/pixel: 1.500",
            "eye rays:              1152",
            "total rays:            1152",
            "wall time:             0.250 s",
            "output:                edges.png", ""), SummaryText.of(stock()).format());
        assertEquals("frame:                 2 of 1..3",
            lines(stock().withFrame(new RenderResult.Frame(2, 1, 3))).get(0), "a frame of -anim comes first");
    }

    @Test
    void aQualityTargetSaysWhetherItWasMetAndWhy() {
        RenderResult.Quality missed = new RenderResult.Quality(100, "full depth: neither the model nor the rule meets the"
            + " target on the held-out patches", "", 45.5, 45.2, 45.8, 0.9, 1000, 2000, false, false);
        List<String> text = lines(quality(missed));
        assertEquals(List.of(
            "policy:                learned in the render (compiled J48 (41 nodes), cutoff 0.35)",
            "grid samples/pixel:    3.200",
            "quality target:        100 dB: full depth: neither the model nor the rule meets the target on the held-out"
                + " patches",
            "estimated PSNR:        45.50 dB (45.20 dB to 45.80 dB at 90% confidence): 1000 pixels drawn over the"
                + " image, 2000 samples traced to measure them",
            "quality met:           no: the estimate is under the target",
            "nodes refined/visited: level 0: 10/20",
            "time deciding:         1.00% of render thread time"), text.subList(9, text.size()));

        RenderResult.Quality unsure = new RenderResult.Quality(40, "the model", "", 40.2, 39.9, 40.5, 0.9, 1000, 2000,
            false, false);
        assertEquals("by the estimate, but not with 90% confidence", SummaryText.of(quality(unsure)).value("quality met"));

        RenderResult.Quality cheapest = new RenderResult.Quality(15, "Sunflow's rule", "wave 1: contrast 0.1 x1"
            + " (ratio 1.00)", 38.0, 37.5, 38.5, 0.9, 1000, 2000, true, true);
        List<String> exceeded = lines(quality(cheapest));
        assertEquals("quality target:        15 dB: Sunflow's rule (wave 1: contrast 0.1 x1 (ratio 1.00))",
            exceeded.get(11));
        assertEquals(List.of("quality met:           yes, with 90% confidence",
            "quality note:          every wave took the cheapest setting of its family, so the image lies above the"
                + " target at the least this render traces: a lower target would cost no less"), exceeded.subList(13, 15));
        assertNull(SummaryText.of(quality(unsure)).value("quality note"), "no note unless every wave was the cheapest");
    }

    @Test
    void aSparkRendersSummaryHasTheLinesUsersRead() {
        assertEquals(String.join(System.lineSeparator(),
            "frame:                       1 of 1..3",
            "scene:                       scenes/include_textured.sc",
            "resolution:                  80x60",
            "sampler:                     lass (learned in the render)",
            "aa min/max:                  0 2",
            "filter:                      gaussian",
            "primary samples/pixel:       12.603",
            "eye rays:                    60496",
            "total rays:                  113784",
            "master:                      local[2,2]",
            "executors used:              2 (0@node-a, 1@node-b)",
            "tasks:                       4 of 20 buckets (5x4 of 16 px)",
            "shipped:                     scene folder 30 files, 79.7 kB; model 4.5 kB",
            "stage: checks on the driver: 1.520 s",
            "stage: spark start-up:       6.166 s, executors 0.250 s",
            "stage: render:               8.891 s (in tasks: 0.653 s loading scenes, 2.476 s rendering)",
            "  learning on the driver:    2.828 s: 15 full-depth patches, J48 -C 0.25 -M 2, cutoff 0.35",
            "  buckets:                   20, 4 tasks, 5.488 s (each task traces the driver's patches in its buckets"
                + " again)",
            "stage: assemble and write:   0.055 s",
            "wall time:                   16.633 s",
            "output:                      out/f.0001.png",
            "failed task attempts:        4, retried by Spark (first: task 1 attempt 0 on executor 0:"
                + " ExecutorLostFailure (executor 0 exited))", ""), SummaryText.of(SparkResultTest.learnedFrame()).format());

        String rule = SummaryText.of(SparkResultTest.ruleFrame()).format();
        assertEquals(String.join(System.lineSeparator(),
            "master:                      spark://127.0.0.1:7077",
            "executors used:              1 (0@node-a)",
            "tasks:                       3 of 20 buckets (5x4 of 16 px)",
            "shipped:                     none (--shared-fs)",
            "stage: checks on the driver: 0.012 s",
            "stage: spark start-up:       0.000 s",
            "stage: render:               2.500 s (in tasks: 0.100 s loading scenes, 1.250 s rendering)",
            "  learning on the driver:    0.500 s: 4 full-depth patches, Sunflow's contrast rule (learning would not pay"
                + " for itself)",
            "  buckets:                   20, 3 tasks, 2.000 s (each task traces the driver's patches in its buckets"
                + " again)",
            "stage: assemble and write:   0.010 s",
            "wall time:                   2.522 s",
            "output:                      out/f.png", ""),
            rule.substring(rule.indexOf("master:")), "no frame line, no failed attempts");
    }

    @Test
    void aSparkStoreHitHasTheLocalRendersStoreLinesAfterWhatWasShipped() {
        String text = SummaryText.of(SparkResultTest.storedFrame()).format();
        assertEquals(String.join(System.lineSeparator(),
            "shipped:                     scene folder 37 files, 95.7 kB",
            "model store:                 used store/637e.model, learned on scenes/gumbo_teapot.sc at"
                + " 2026-12-22T14:38:09Z; its learning: 60 patches, 5.68 s, 107100 samples; nothing trained in this"
                + " render",
            "stored cutoff:               0.668 on 8 probe patches: error 0.07171 against the rule's 0.06477 (at least"
                + " 1.018x, 75% sure), 0.824x its samples: kept, no other patch traced",
            "stage: checks on the driver: 0.800 s", ""),
            text.substring(text.indexOf("shipped:"), text.indexOf("stage: spark start-up:")));
        assertNull(SummaryText.of(SparkResultTest.learnedFrame()).value("model store"), "no store, no line");
    }

    @Test
    void aQualityTargetsWavesAreStagesAndItsEstimateIsALocalRendersLines() {
        String text = SummaryText.of(SparkResultTest.qualityFrame()).format();
        assertEquals(String.join(System.lineSeparator(),
            "  buckets:                   15, 5 tasks, 3.071 s (each task traces the driver's patches in its buckets"
                + " again)",
            "    wave 1:                  5 buckets, 3 tasks, 2.279 s: cutoff 0.6221",
            "    wave 2:                  10 buckets, 2 tasks, 0.792 s: full depth",
            "stage: assemble and write:   0.010 s",
            "wall time:                   7.522 s",
            "quality target:              40 dB: the model (wave 1: cutoff 0.6221 (ratio 1.00); wave 2: full depth"
                + " (ratio 3.10))",
            "estimated PSNR:              40.21 dB (39.92 dB to 40.51 dB at 90% confidence): 14400 pixels drawn over the"
                + " image, 41049 samples traced to measure them",
            "quality met:                 by the estimate, but not with 90% confidence",
            "output:                      q.png", ""), text.substring(text.indexOf("  buckets:")));
    }

    @Test
    void aModelTheMatchTurnedDownIsNamedWithTheRule() {
        SparkResult.DriverLearning matched = new SparkResult.DriverLearning(1.0, 15, RenderResult.Outcome.RULE_BY_MATCH,
            "J48 -C 0.25 -M 2", 0.4, 20, 4, 3.0);
        RenderResult frame = SparkResultTest.learnedFrame();
        SparkResult s = frame.spark();
        RenderResult result = new RenderResult(null, frame.scene(), 80, 60, "lass", 0, 2, "gaussian", SparkResultTest.SAMPLES, 1L, null,
            null, RenderResult.Files.NONE, new SparkResult(s.master(), s.policy(), s.executors(), s.tasks(),
            s.shipped(), s.stages(), matched, 0, null));
        assertEquals("1.000 s: 15 full-depth patches, J48 -C 0.25 -M 2, not cheaper than Sunflow's rule at its quality:"
            + " the rule renders", SummaryText.of(result).value("  learning on the driver"));
        assertNull(SummaryText.of(result).value("output"), "no image, no output line");
    }

    /** A learning render at a fixed cutoff, with a reference, a saved model and an image. */
    static RenderResult learned(ErrorReport error) {
        RenderResult.Learning learning = new RenderResult.Learning(RenderResult.Outcome.LEARNED, 0.1f, null,
            new RenderResult.Patches(24, 8, 0.25, 0.5, 18.5), new RenderResult.Training(0.75, 0.5, 0.25,
                "J48 -C 0.25 -M 2", 1200, 1500, 90, null), null, false, 0, null,
            new RenderResult.Buckets(12, 1.25, 3.5), null);
        RenderResult.Session session = new RenderResult.Session("learned in the render", "compiled J48 (41 nodes)", 0.4,
            null, 4.25, learning, List.of(), 0, 2, 0.02, 0, false, 0, null, null);
        return new RenderResult(null, "scenes/glass.sc", 96, 64, "lass", 0, 2, "gaussian", STOCK_SAMPLES, 2_000_000_000L,
            session, new RenderResult.Reference("full.png", error),
            new RenderResult.Files("learned.png", null, "learned.model", null, null));
    }

    @Test
    void aLearningRendersSummaryNamesItsPhasesErrorAndFiles() {
        RenderSummary text = SummaryText.of(learned(new ErrorReport(0.0043, 47.32, 0.1234, 7, 6144, 0)));
        assertEquals("learned in the render (compiled J48 (41 nodes), cutoff 0.4)", text.value("policy"));
        assertEquals("4.250", text.value("grid samples/pixel"));
        assertEquals("24 of 8x8 pixels (25.00% of the image), 0.50 s, 18.500 samples/pixel",
            text.value("full-depth patches"));
        assertEquals("0.75 s (0.50 s building, 0.25 s compiling), J48 -C 0.25 -M 2 on 1200 of 1500 instances (90 refine),"
            + " no cross-validation", text.value("training"));
        assertNull(text.value("quality match"), "a fixed cutoff: no match line");
        assertEquals("12, 1.25 s, 3.500 samples/pixel", text.value("buckets"));
        assertEquals("full.png", text.value("reference"));
        assertEquals("0.004300", text.value("RMSE"));
        assertEquals("47.32 dB", text.value("PSNR"));
        assertEquals("0.1234 (summed RGB)", text.value("largest pixel error"));
        assertEquals("7 pixels (summed RGB error > 0.1)", text.value("visible errors"));
        assertEquals("learned.model", text.value("model"));
        assertEquals("learned.png", text.value("output"));
        // An image equal to its reference: PSNR "inf".
        assertEquals("inf dB", SummaryText.of(learned(new ErrorReport(0, Double.POSITIVE_INFINITY, 0, 0, 6144, 0)))
            .value("PSNR"));
    }

    @Test
    void aModelOfTheFirstPatchesThatLostSaysTheOtherPatchesAreNotTraced() {
        RenderResult.Match early = new RenderResult.Match(0.35, 0.1, 0.2, 9, true, 2e-4, 1e-4, false, 1.25, 0.5, 1.4,
            true);
        RenderResult.Learning learning = new RenderResult.Learning(RenderResult.Outcome.RULE_BY_MATCH, 0.1f, null,
            new RenderResult.Patches(11, 8, 0.07, 0.3, 18.0), null, early, false, 5, null, null, null);
        RenderResult.Session session = new RenderResult.Session("learned in the render", "compiled REPTree (9 nodes)",
            0.35, null, 2.5, learning, List.of(), 0, 2, 0.01, 0, false, 0, null, null);
        RenderResult result = new RenderResult(null, "scenes/flat_room.sc", 128, 72, "lass", 0, 2, "box", STOCK_SAMPLES,
            1L, session, null, RenderResult.Files.NONE);
        assertEquals("a model of the first 11 full-depth patches reaches at no cutoff the error of Sunflow's contrast"
            + " 0.1: the buckets render with the rule, and the other patches are not traced (a saved model keeps cutoff"
            + " 0.35)", SummaryText.of(result).value("note"));
    }

    @Test
    void aStoreHitSaysWhereItsModelWasLearnedAndWhatTheProbeShowedOfItsCutoff() {
        RenderResult.CutoffCheck kept = new RenderResult.CutoffCheck(0.578125, 8, 0.1054, 0.09474, 0.937, 0.674, true);
        RenderResult.Stored hit = new RenderResult.Stored("3fa2", "store/3fa2.model", true, false,
            "scenes/gumbo_teapot.sc", "2026-12-22T12:24:42Z", 144, 24.86, 257040, null, "LEARNED", kept);
        RenderResult.Session session = new RenderResult.Session("learned (stored model 3fa2)",
            "compiled REPTree (71 nodes)", 0.578125, null, 5.6, null, List.of(), 0, 2, 0.01, 0, false, 0, null, hit);
        RenderResult result = new RenderResult(null, "scenes/gumbo_view_side.sc", 256, 144, "lass", 0, 2, "gaussian",
            STOCK_SAMPLES, 1L, session, null, RenderResult.Files.NONE);
        var text = SummaryText.of(result);
        assertEquals("used store/3fa2.model, learned on scenes/gumbo_teapot.sc at 2026-12-22T12:24:42Z; its learning:"
            + " 144 patches, 24.86 s, 257040 samples; nothing trained in this render", text.value("model store"));
        assertEquals("0.5781 on 8 probe patches: error 0.1054 against the rule's 0.09474 (at least 0.937x, 75% sure),"
            + " 0.674x its samples: kept, no other patch traced", text.value("stored cutoff"));
        RenderResult.Stored refused = new RenderResult.Stored("3fa2", "store/3fa2.model", true, false,
            "scenes/gumbo_teapot.sc", null, -1, -1, -1, null, "LEARNED",
            new RenderResult.CutoffCheck(1.0, 8, 0.9, 0.09, 4.2, 0.3, false));
        RenderResult other = new RenderResult(null, "scenes/gumbo_view_side.sc", 256, 144, "lass", 0, 2, "gaussian",
            STOCK_SAMPLES, 1L, FrameResult.withStored(session, refused), null, RenderResult.Files.NONE);
        assertEquals("1 on 8 probe patches: error 0.9000 against the rule's 0.09000 (at least 4.200x, 75% sure), 0.300x"
            + " its samples: refused, it misjudges this image (the render goes on as a match without a store does)",
            SummaryText.of(other).value("stored cutoff"));
    }
}
