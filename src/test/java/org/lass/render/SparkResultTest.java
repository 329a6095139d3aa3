package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.lass.io.JsonText;

/**
 * {@code lass spark}'s typed result, built by hand with a Spark part: its JSON reads back into the
 * same result, and a result that cannot be is refused. The fixtures serve {@link SummaryTextTest},
 * where the summary's wording is checked. Real Spark runs: {@code org.lass.spark.SparkRenderTest}
 * and {@code SparkFaultsTest}.
 */
class SparkResultTest {
    static final RenderResult.Samples SAMPLES = new RenderResult.Samples(12.603, 60496, 53288, 0, 0, 0, 113784);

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

    /** A store hit on the driver ({@code --learn --store DIR}): the probe's 8 patches confirmed the stored cutoff. */
    static RenderResult storedFrame() {
        RenderResult.Stored hit = new RenderResult.Stored("637e", "store/637e.model", true, false,
            "scenes/gumbo_teapot.sc", "2026-12-22T14:38:09Z", 60, 5.68, 107100, null, "LEARNED",
            new RenderResult.CutoffCheck(0.66796875, 8, 0.07171, 0.06477, 1.018, 0.824, true));
        SparkResult spark = new SparkResult("local[2]", "learned (stored model 637e)",
            List.of(new SparkResult.Executor("driver", "vm")), new SparkResult.Tasks(6, 15, 5, 3, 32),
            new SparkResult.Shipped(37, 95700, null), new SparkResult.Stages(0.8, 5.3, 0, 9.7, 0.3, 11.2, 0.18),
            new SparkResult.DriverLearning(1.595, 8, RenderResult.Outcome.LEARNED, "REPTree -M 20", 0.66796875, 15, 6,
                7.324), 0, null, hit);
        return new RenderResult(null, "scenes/gumbo_view_side.sc", 160, 90, "lass", 0, 2, "gaussian", SAMPLES,
            16_006_000_000L, null, null, RenderResult.Files.NONE.withImage("hit.png"), spark);
    }

    @Test
    void theJsonReadsBackIntoTheSameResult() {
        for (RenderResult result : List.of(learnedFrame(), ruleFrame(), qualityFrame(), storedFrame())) {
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
        assertNull(part.get("stored"), "no store, a null part");
        @SuppressWarnings("unchecked")
        Map<String, Object> stored = (Map<String, Object>) ((Map<String, Object>) JsonText.readObject(
            ResultJson.write(storedFrame())).get("spark")).get("stored");
        assertEquals(List.of(true, "store/637e.model", "scenes/gumbo_teapot.sc", 60), List.of(stored.get("hit"),
            stored.get("entry"), stored.get("learnedOn"), stored.get("patches")));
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
