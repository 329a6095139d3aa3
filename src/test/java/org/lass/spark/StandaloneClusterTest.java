package org.lass.spark;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.lass.render.SparkResult;
import org.lass.render.ImageSettings;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.render.UsageException;
import org.lass.testkit.JobRun;

/**
 * A real standalone Spark cluster on this machine ({@link SparkCluster}: Spark's {@code Master} and
 * one {@code Worker} in their own JVMs), lass's classes sent to the executor as an application jar,
 * the job submitted by {@code lass spark --master spark://...}: the image equals a local render byte
 * for byte. Then faults, with the same cluster: the executor JVM killed with {@code kill -9} while the
 * frame's tasks run (the worker starts another, Spark retries the lost tasks, same bytes), and last
 * the Worker killed (its executor goes with it, none comes back: one line naming the lost executor
 * after {@code --executor-timeout}, and no image).
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
@Timeout(value = 240, unit = TimeUnit.SECONDS)
class StandaloneClusterTest {
    /** Big enough that tasks are still running a moment after the first one starts. */
    static final ImageSettings FAULT_IMAGE = SparkFaultsTest.IMAGE;

    @TempDir
    static Path folder;

    private SparkCluster cluster;

    @BeforeAll
    void startCluster() throws Exception {
        cluster = new SparkCluster(folder).start(2);
    }

    @AfterAll
    void stopCluster() throws InterruptedException {
        if (cluster != null) {
            cluster.close();
        }
    }

    @Test
    @Order(1)
    void aJobOnAStandaloneMasterAndWorkerEqualsALocalRender() throws Exception {
        Path local = folder.resolve("local.png");
        Path clusterImage = folder.resolve("cluster.png");
        ImageSettings image = SparkRenderTest.SMALL.withFilter("mitchell").withAntiAliasing(0, 1);
        JobRun.of(job(image, local)).result();
        JobRun s = SparkRuns.run(job(image, clusterImage), cluster.settings(90));
        assertEquals(1, s.results().size(), s.err() + cluster.log("master") + cluster.log("worker"));
        assertArrayEquals(Files.readAllBytes(local), Files.readAllBytes(clusterImage), "cluster image differs");
        // The executor is the worker's JVM, not the driver.
        List<SparkResult.Executor> executors = s.spark().executors();
        assertEquals(1, executors.size(), s.out());
        assertNotEquals("driver", executors.get(0).id(), s.out());
        assertEquals(cluster.url(), s.spark().master(), s.out());
    }

    private static RenderJob job(ImageSettings image, Path output) {
        return SparkRenderTest.job(SparkRenderTest.SCENE, image, new PolicyChoice.Stock(), output);
    }

    private Path faultReference() {
        Path local = folder.resolve("fault-local.png");
        if (!Files.exists(local)) {
            JobRun.of(job(FAULT_IMAGE, local)).result();
        }
        return local;
    }

    /** The fault job on the cluster in 8 tasks, started now; what it threw is the future's. */
    private CompletableFuture<JobRun> sparkJob(Path image, int executorTimeout) {
        return CompletableFuture.supplyAsync(() -> SparkRuns.run(job(FAULT_IMAGE, image),
            cluster.settings(executorTimeout).withTiles(8)));
    }

    @Test
    @Order(2)
    void anExecutorKilledWhileTasksRunIsReplacedAndTheImageHasTheSameBytes() throws Exception {
        Path local = faultReference();
        Path image = folder.resolve("after-executor-kill.png");
        List<Path> logsBefore = cluster.executorLogs();
        CompletableFuture<JobRun> job = sparkJob(image, 120);
        cluster.awaitRunningTask(logsBefore, 120);
        List<ProcessHandle> executors = cluster.executors();
        assertEquals(1, executors.size(), "executor JVMs: " + executors);
        assertTrue(executors.get(0).destroyForcibly(), "kill -9 the executor");
        JobRun s = job.get(180, TimeUnit.SECONDS);
        assertEquals(1, s.results().size(), s.err() + cluster.log("worker"));
        SparkResult spark = s.spark();
        System.out.printf("after kill -9 of the executor: %d failed attempts (first: %s), executors %s, render %.3f s%n",
            spark.failedAttempts(), spark.firstFailedAttempt() == null ? "none" : spark.firstFailedAttempt().text(),
            spark.executors(), spark.stages().render());
        assertArrayEquals(Files.readAllBytes(local), Files.readAllBytes(image), "the image after the kill differs");
        // The tasks running on the killed executor failed (at most all 8) and were retried elsewhere.
        assertTrue(spark.failedAttempts() >= 1 && spark.failedAttempts() <= spark.tasks().count(), s.out());
        SparkResult.FailedAttempt first = spark.firstFailedAttempt();
        assertEquals(0, first.attempt(), s.out());
        assertEquals("0", first.executor(), s.out());
        assertTrue(first.reason().contains("ExecutorLostFailure") || first.reason().contains("exited"), first.reason());
        List<String> ids = spark.executors().stream().map(SparkResult.Executor::id).toList();
        assertTrue(ids.size() <= 2 && ids.contains("1"), "the replacement executor (id 1) rendered: " + ids);
    }

    @Test
    @Order(3)
    void aKilledWorkerFailsTheJobInOneLineAndWritesNoImage() throws Exception {
        List<Path> logsBefore = cluster.executorLogs();
        Path lost = folder.resolve("lost.png");
        CompletableFuture<JobRun> doomed = sparkJob(lost, 20);
        cluster.awaitRunningTask(logsBefore, 120);
        long t0 = System.nanoTime();
        assertTrue(cluster.worker.destroyForcibly().waitFor(30, TimeUnit.SECONDS), "kill -9 the worker");
        java.util.concurrent.ExecutionException thrown = assertThrows(java.util.concurrent.ExecutionException.class,
            () -> doomed.get(120, TimeUnit.SECONDS));
        double seconds = (System.nanoTime() - t0) / 1e9;
        Throwable f = thrown.getCause();
        System.out.printf("after kill -9 of the worker: failed after %.1f s: %s%n", seconds, f);
        // A failure, not a usage error (exit 1 on the command line), whose message (one line there) names the lost
        // executor and the timeout.
        assertTrue(f instanceof RuntimeException && !(f instanceof UsageException), String.valueOf(f));
        String message = f.getMessage().replaceAll("\\s*[\\r\\n]+\\s*", " ").trim();
        assertTrue(message.matches("no Spark executor left for the job \\(lost executor \\d+ \\([^\\n]+\\)\\)"
            + " and none registered again within 20 s \\(see --executor-timeout\\); the frame is not written"), message);
        assertTrue(seconds >= 20 && seconds < 80, "the failure took " + seconds + " s");
        assertFalse(Files.exists(lost), "an image was written");
        try (var files = Files.list(folder)) {
            assertEquals(List.of(), files.filter(p -> p.getFileName().toString().startsWith(".lost.png")).toList());
        }
    }
}
