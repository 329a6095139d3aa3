package org.lass.spark;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.lass.testkit.Args.concat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;

import org.lass.io.JsonText;
import org.lass.render.RenderResult;
import org.lass.render.SparkResult;
import org.lass.render.ResultJson;
import org.lass.cli.CliRun;
import org.lass.render.SummaryText;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * A task whose first attempt fails (injected with the test-only setting {@value
 * RenderTiles#FAIL_FIRST_ATTEMPT}) is retried by Spark and the image has the bytes of a local render;
 * without retries the job fails in one line; a third job from the same driver JVM renders the same
 * bytes again. Killed executors and workers: {@link StandaloneClusterTest}.
 */
class SparkFaultsTest {
    /** Big enough that tasks are still running a moment after the first one starts. */
    static final String[] FLAGS = {"-filter", "mitchell", "-aa", "0", "2", "-resolution", "160", "120"};
    static final String TILES = "8";

    @TempDir
    Path folder;

    private Path localReference() throws Exception {
        Path local = folder.resolve("local.png");
        CliRun r = SparkRenderTest.lass(SparkRenderTest.args("render", SparkRenderTest.SCENE, local, FLAGS));
        assertEquals(0, r.code(), r.err());
        return local;
    }

    @Test
    @Timeout(value = 120, unit = TimeUnit.SECONDS)
    void aTaskFailingItsFirstAttemptIsRetriedWithTheSameBytes() throws Exception {
        Path local = localReference();
        Path retried = folder.resolve("retried.png");
        // local[2,2]: two threads, and Spark retries a failed task once (plain local[N] never retries).
        CliRun s = SparkRenderTest.lass(SparkRenderTest.args("spark", SparkRenderTest.SCENE, retried, FLAGS,
            "--tiles", TILES, "--master", "local[2,2]", "--conf", RenderTiles.FAIL_FIRST_ATTEMPT + "=true"));
        assertEquals(0, s.code(), s.err());
        assertArrayEquals(Files.readAllBytes(local), Files.readAllBytes(retried), "the retried render differs");
        SparkResult spark = s.spark();
        assertEquals(Integer.parseInt(TILES), spark.tasks().count(), s.out());
        assertEquals(spark.tasks().count(), spark.failedAttempts(), "every task's first attempt failed once: " + s.out());
        SparkResult.FailedAttempt first = spark.firstFailedAttempt();
        assertEquals(0, first.attempt(), s.out());
        assertEquals("driver", first.executor(), s.out());
        assertTrue(first.task() >= 0 && first.task() < spark.tasks().count(), s.out());
        assertTrue(first.reason().contains("injected failure of task " + first.task() + "'s first attempt"), first.reason());
        // What the user reads is the summary of this result, count and first attempt included (its wording: SummaryTextTest).
        assertEquals(SummaryText.of(s.result()).format(), s.out());

        // Without retries the same fault ends the job in one line, and no image is written.
        Path never = folder.resolve("never.png");
        CliRun f = SparkRenderTest.lass(SparkRenderTest.args("spark", SparkRenderTest.SCENE, never, FLAGS,
            "--tiles", TILES, "--master", "local[2]", "--conf", RenderTiles.FAIL_FIRST_ATTEMPT + "=true"));
        assertEquals(1, f.code(), f.err());
        assertTrue(f.err().startsWith("lass: error: the Spark job failed: ") && f.err().contains("injected failure")
            && f.err().strip().lines().count() == 1, f.err());
        assertFalse(Files.exists(never));

        // Load: a third job from the same driver JVM, after a failed one, is as good as the first; its result
        // as --json prints it: one line that reads back into the same result.
        Path third = folder.resolve("third.png");
        CliRun t = SparkRenderTest.lass(SparkRenderTest.args("spark", SparkRenderTest.SCENE, third, FLAGS,
            "--tiles", TILES, "--master", "local[2]", "--json"));
        assertEquals(0, t.code(), t.err());
        assertArrayEquals(Files.readAllBytes(local), Files.readAllBytes(third), "the third job's image differs");
        assertEquals(0, t.spark().failedAttempts(), t.out());
        assertNull(t.spark().firstFailedAttempt(), t.out());
        List<String> lines = t.out().lines().toList();
        assertEquals(1, lines.size(), t.out());
        assertEquals(ResultJson.write(t.result()), lines.get(0));
        assertEquals(t.result(), JsonText.read(lines.get(0), RenderResult.class), t.out());
        assertEquals(Integer.parseInt(TILES), t.spark().tasks().count(), t.out());
    }

    @Test
    @Timeout(value = 300, unit = TimeUnit.SECONDS)
    void retriedTasksOfAQualityTargetsWavesGiveTheSameBytesAndProbes() throws Exception {
        // Every wave's tasks fail their first attempt: the retries render the same buckets with the same policy and
        // send back the same probes, so every later wave is set as the local render sets it. The result prints as one
        // line of JSON that reads back, its waves and quality included.
        String scene = SparkRenderTest.PROJECT.resolve("scenes/gumbo_teapot.sc").toString();
        String[] flags = {"-resolution", "160", "90", "-aa", "0", "2", "--quality", "40", "-v", "0"};
        Path local = folder.resolve("quality-local.png");
        CliRun r = SparkRenderTest.lass(concat(concat(new String[] {"render", scene}, flags), "-o", local.toString()));
        assertEquals(0, r.code(), r.err());
        Path retried = folder.resolve("quality-retried.png");
        CliRun s = SparkRenderTest.lass(concat(concat(new String[] {"spark", scene}, flags), "--master", "local[2,2]",
            "--conf", RenderTiles.FAIL_FIRST_ATTEMPT + "=true", "--json", "-o", retried.toString()));
        assertEquals(0, s.code(), s.err());
        assertArrayEquals(Files.readAllBytes(local), Files.readAllBytes(retried), "the retried waves' image differs");
        assertEquals(s.spark().tasks().count(), s.spark().failedAttempts(), s.out());
        SparkResult.DriverLearning learning = s.spark().learning();
        assertEquals(r.session().learning().quality(), learning.quality(), s.out());
        assertFalse(learning.waves().isEmpty(), s.out());
        List<String> lines = s.out().lines().toList();
        assertEquals(1, lines.size(), s.out());
        assertEquals(s.result(), JsonText.read(lines.get(0), RenderResult.class), s.out());
    }
}
