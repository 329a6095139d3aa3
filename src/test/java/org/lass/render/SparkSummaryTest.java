package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.lass.io.JsonText;

/**
 * {@code lass spark}'s summary and JSON, formatted from a hand-built {@link RenderResult} with a
 * Spark part: the exact lines users have read since the summary was text (labels, order, number
 * formats), and a JSON that reads back into the same result. Real Spark runs: {@code
 * org.lass.spark.SparkRenderTest} and {@code SparkFaultsTest}.
 */
class SparkSummaryTest {
    private static final RenderResult.Samples SAMPLES = new RenderResult.Samples(12.603, 60496, 53288, 0, 0, 0, 113784);

    /** The first frame of an animation, learned on the driver, a shipped model, four retried attempts. */
    static RenderResult learnedFrame() {
        SparkResult spark = new SparkResult("local[2,2]", "learned in the render",
            List.of(new SparkResult.Executor("0", "node-a"), new SparkResult.Executor("1", "node-b")),
            new SparkResult.Tasks(4, 20, 5, 4, 16), new SparkResult.Shipped(30, 79749, 4521L),
            new SparkResult.Stages(1.5204, 6.1661, 0.25, 8.8912, 0.6534, 2.4761, 0.0554),
            new SparkResult.DriverLearning(2.8281, 15, RenderResult.Outcome.LEARNED, "J48 -C 0.25 -M 2", 0.35, 20, 4,
                5.4884), 4, new SparkResult.FailedAttempt(1, 0, "0", "ExecutorLostFailure (executor 0 exited)"));
        return new RenderResult(new RenderResult.Frame(1, 1, 3), "scenes/include_textured.sc", 80, 60, "lass", 0, 2,
            "gaussian", SAMPLES, 16_633_400_000L, null, null, RenderResult.Files.NONE.withImage("out/f.0001.png"), spark);
    }

    /** A later frame: no start-up, the scene at the driver's paths, the probe sent the buckets to the rule. */
    static RenderResult ruleFrame() {
        SparkResult spark = new SparkResult("spark://127.0.0.1:7077", "learned in the render",
            List.of(new SparkResult.Executor("0", "node-a")), new SparkResult.Tasks(3, 20, 5, 4, 16), null,
            new SparkResult.Stages(0.0121, 0, 0, 2.5, 0.1, 1.25, 0.01),
            new SparkResult.DriverLearning(0.5, 4, RenderResult.Outcome.RULE_BY_PROBE, null, 0.5, 20, 3, 2.0), 0, null);
        return new RenderResult(null, "scenes/include_textured.sc", 80, 60, "lass", 0, 2, "gaussian", SAMPLES,
            2_522_100_000L, null, null, RenderResult.Files.NONE.withImage("out/f.png"), spark);
    }

    @Test
    void theSummaryHasTheLinesUsersRead() {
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
                + " ExecutorLostFailure (executor 0 exited))", ""), SummaryText.of(learnedFrame()).format());

        String rule = SummaryText.of(ruleFrame()).format();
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

    /** A render to a quality: two waves, each a stage, and the quality lines of a local render after the stages. */
    static RenderResult qualityFrame() {
        RenderResult.Quality quality = new RenderResult.Quality(40, "the model", "wave 1: cutoff 0.6221 (ratio 1.00);"
            + " wave 2: full depth (ratio 3.10)", 40.21, 39.92, 40.51, 0.9, 14400, 41049, false, false);
        SparkResult.DriverLearning learning = new SparkResult.DriverLearning(4.484, 31, RenderResult.Outcome.LEARNED,
            "REPTree -M 20", 0.6289, 15, 5, 3.071, List.of(new SparkResult.Wave(1, "cutoff 0.6221", 5, 3, 2.279),
            new SparkResult.Wave(2, "full depth", 10, 2, 0.792)), quality);
        SparkResult spark = new SparkResult("local[2]", "learned in the render",
            List.of(new SparkResult.Executor("driver", "vm")), new SparkResult.Tasks(5, 15, 5, 3, 32), null,
            new SparkResult.Stages(0.0121, 0, 0, 7.5, 0.1, 1.25, 0.01), learning, 0, null);
        return new RenderResult(null, "scenes/gumbo_teapot.sc", 160, 90, "lass", 0, 2, "gaussian", SAMPLES,
            7_522_100_000L, null, null, RenderResult.Files.NONE.withImage("q.png"), spark);
    }

    @Test
    void aQualityTargetsWavesAreStagesAndItsEstimateIsALocalRendersLines() {
        String text = SummaryText.of(qualityFrame()).format();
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
        assertEquals(qualityFrame(), JsonText.read(ResultJson.write(qualityFrame()), RenderResult.class));
    }

    @Test
    void aModelTheMatchTurnedDownIsNamedWithTheRule() {
        SparkResult.DriverLearning matched = new SparkResult.DriverLearning(1.0, 15, RenderResult.Outcome.RULE_BY_MATCH,
            "J48 -C 0.25 -M 2", 0.4, 20, 4, 3.0);
        RenderResult frame = learnedFrame();
        SparkResult s = frame.spark();
        RenderResult result = new RenderResult(null, frame.scene(), 80, 60, "lass", 0, 2, "gaussian", SAMPLES, 1L, null,
            null, RenderResult.Files.NONE, new SparkResult(s.master(), s.policy(), s.executors(), s.tasks(),
            s.shipped(), s.stages(), matched, 0, null));
        assertEquals("1.000 s: 15 full-depth patches, J48 -C 0.25 -M 2, not cheaper than Sunflow's rule at its quality:"
            + " the rule renders", SummaryText.of(result).value("  learning on the driver"));
        assertNull(SummaryText.of(result).value("output"), "no image, no output line");
    }

    @Test
    void theJsonReadsBackIntoTheSameResult() {
        for (RenderResult result : List.of(learnedFrame(), ruleFrame())) {
            String json = ResultJson.write(result);
            assertEquals(-1, json.indexOf('\n'), json);
            assertEquals(result, JsonText.read(json, RenderResult.class), json);
        }
        Map<String, Object> spark = JsonText.readObject(ResultJson.write(learnedFrame()));
        @SuppressWarnings("unchecked")
        Map<String, Object> part = (Map<String, Object>) spark.get("spark");
        assertEquals(4, part.get("failedAttempts"));
        assertEquals(Map.of("task", 1, "attempt", 0, "executor", "0", "reason", "ExecutorLostFailure (executor 0 exited)"),
            part.get("firstFailedAttempt"));
        // A local render's JSON has the part, null.
        RenderResult local = new RenderResult(null, "s.sc", 8, 6, "bucket", 0, 0, "box", SAMPLES, 1L, null, null,
            RenderResult.Files.NONE);
        assertNull(local.spark());
        assertEquals(local, JsonText.read(ResultJson.write(local), RenderResult.class));
    }

    @Test
    void failedAttemptsComeWithTheFirstOrNotAtAll() {
        SparkResult s = learnedFrame().spark();
        assertThrows(IllegalArgumentException.class, () -> new SparkResult(s.master(), s.policy(), s.executors(),
            s.tasks(), s.shipped(), s.stages(), s.learning(), 2, null));
        assertThrows(IllegalArgumentException.class, () -> new SparkResult(s.master(), s.policy(), s.executors(),
            s.tasks(), s.shipped(), s.stages(), s.learning(), 0, s.firstFailedAttempt()));
        assertThrows(IllegalArgumentException.class, () -> new SparkResult.DriverLearning(1, 4,
            RenderResult.Outcome.RULE_BY_PROBE, "J48", 0.5, 20, 3, 1));
    }
}
