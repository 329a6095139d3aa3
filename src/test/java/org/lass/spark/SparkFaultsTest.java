package org.lass.spark;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;

import org.lass.io.JsonText;
import org.lass.render.ImageSettings;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.render.RenderResult;
import org.lass.render.ResultJson;
import org.lass.render.SparkResult;
import org.lass.render.SummaryText;
import org.lass.render.UsageException;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * A task whose first attempt fails (injected with the test-only setting {@value
 * RenderTiles#FAIL_FIRST_ATTEMPT}) is retried by Spark and the image has the bytes of a local render;
 * without retries the job fails (a failure, not a usage error); a third job from the same driver JVM
 * renders the same bytes again. Typed jobs through {@link SparkRuns}. Killed executors and workers: {@link StandaloneClusterTest}.
 */
class SparkFaultsTest {
    /** Big enough that tasks are still running a moment after the first one starts. */
    static final ImageSettings IMAGE = SparkRenderTest.SMALL.withFilter("mitchell").withAntiAliasing(0, 2)
        .withResolution(160, 120);
    static final int TILES = 8;
    static final String FAIL_FIRST = RenderTiles.FAIL_FIRST_ATTEMPT + "=true";

    @TempDir
    Path folder;

    private Path localReference() throws Exception {
        Path local = folder.resolve("local.png");
        JobRun.of(job(local)).result();
        return local;
    }

    private static RenderJob job(Path output) {
        return SparkRenderTest.job(SparkRenderTest.SCENE, IMAGE, new PolicyChoice.Stock(), output);
    }

    @Test
    @Timeout(value = 120, unit = TimeUnit.SECONDS)
    void aTaskFailingItsFirstAttemptIsRetriedWithTheSameBytes() throws Exception {
        Path local = localReference();
        Path retried = folder.resolve("retried.png");
        // local[2,2]: two threads, and Spark retries a failed task once (plain local[N] never retries).
        JobRun s = SparkRuns.run(job(retried), "local[2,2]", TILES, FAIL_FIRST);
        assertArrayEquals(Files.readAllBytes(local), Files.readAllBytes(retried), "the retried render differs");
        SparkResult spark = s.spark();
        assertEquals(TILES, spark.tasks().count(), s.out());
        assertEquals(spark.tasks().count(), spark.failedAttempts(), "every task's first attempt failed once: " + s.out());
        SparkResult.FailedAttempt first = spark.firstFailedAttempt();
        assertEquals(0, first.attempt(), s.out());
        assertEquals("driver", first.executor(), s.out());
        assertTrue(first.task() >= 0 && first.task() < spark.tasks().count(), s.out());
        assertTrue(first.reason().contains("injected failure of task " + first.task() + "'s first attempt"), first.reason());
        // What the user reads is the summary of this result, count and first attempt included (its wording: SummaryTextTest).
        assertEquals(SummaryText.of(s.result()).format(), s.out());

        // Without retries the same fault ends the job (a failure, not a usage error: exit 1 on the command line),
        // and no image is written.
        Path never = folder.resolve("never.png");
        RuntimeException f = assertThrows(RuntimeException.class, () -> SparkRuns.run(job(never), "local[2]", TILES,
            FAIL_FIRST));
        assertFalse(f instanceof UsageException, f.toString());
        assertTrue(f.getMessage().startsWith("the Spark job failed: ") && f.getMessage().contains("injected failure"),
            f.getMessage());
        assertFalse(Files.exists(never));

        // Load: a third job from the same driver JVM, after a failed one, is as good as the first; its result
        // as --json prints it: one line that reads back into the same result.
        Path third = folder.resolve("third.png");
        JobRun t = SparkRuns.run(job(third), "local[2]", TILES);
        assertArrayEquals(Files.readAllBytes(local), Files.readAllBytes(third), "the third job's image differs");
        assertEquals(0, t.spark().failedAttempts(), t.out());
        assertNull(t.spark().firstFailedAttempt(), t.out());
        String json = ResultJson.write(t.result());
        assertEquals(1, json.lines().count(), json);
        assertEquals(t.result(), JsonText.read(json, RenderResult.class), json);
        assertEquals(TILES, t.spark().tasks().count(), t.out());
    }

    @Test
    @Timeout(value = 300, unit = TimeUnit.SECONDS)
    void retriedTasksOfAQualityTargetsWavesGiveTheSameBytesAndProbes() throws Exception {
        // Every wave's tasks fail their first attempt: the retries render the same buckets with the same policy and
        // send back the same probes, so every later wave is set as the local render sets it. The result prints as one
        // line of JSON that reads back, its waves and quality included.
        Path scene = SparkRenderTest.PROJECT.resolve("scenes/gumbo_teapot.sc");
        ImageSettings image = Jobs.image(160, 90, 0, 2);
        PolicyChoice quality = new PolicyChoice.Stock().withQuality(40.0);
        Path local = folder.resolve("quality-local.png");
        JobRun r = JobRun.of(SparkRenderTest.job(scene, image, quality, local));
        Path retried = folder.resolve("quality-retried.png");
        JobRun s = SparkRuns.run(SparkRenderTest.job(scene, image, quality, retried), "local[2,2]", null, FAIL_FIRST);
        assertArrayEquals(Files.readAllBytes(local), Files.readAllBytes(retried), "the retried waves' image differs");
        assertEquals(s.spark().tasks().count(), s.spark().failedAttempts(), s.out());
        SparkResult.DriverLearning learning = s.spark().learning();
        assertEquals(r.session().learning().quality(), learning.quality(), s.out());
        assertFalse(learning.waves().isEmpty(), s.out());
        String json = ResultJson.write(s.result());
        assertEquals(1, json.lines().count(), json);
        assertEquals(s.result(), JsonText.read(json, RenderResult.class), json);
    }
}
