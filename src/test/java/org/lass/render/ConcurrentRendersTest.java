package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CyclicBarrier;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.sampling.Policies;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.testkit.ProjectDir;

/**
 * Several renders in one JVM at once, as Spark runs tasks in one executor: each image equals the
 * same render made alone, byte for byte, and a broken scene loading beside a render fails alone.
 */
class ConcurrentRendersTest {
    static final Path TEXTURED_INCLUDE = Jobs.scene("include_textured.sc");
    static final Path MODEL = ProjectDir.resolve("models/textured_plane-j48-t0.1.model");

    @TempDir
    Path folder;

    private List<RenderJob> renders(String tag) {
        ImageSettings size = Jobs.quiet().withResolution(96, 72);
        return List.of(
            RenderJob.of(TEXTURED_INCLUDE).withImage(size.withThreads(2)).withPolicy(Jobs.policy(Policies.CONTRAST))
                .withOutputs(Jobs.writing(folder.resolve(tag + "-contrast.png"))),
            Jobs.of("edges.sc").withImage(size.withAntiAliasing(0, 2).withFilter("mitchell").withThreads(2))
                .withOutputs(Jobs.writing(folder.resolve(tag + "-stock.png"))),
            RenderJob.of(TEXTURED_INCLUDE).withImage(size.withThreads(1)).withPolicy(new PolicyChoice.Learned(MODEL, null,
                null)).withOutputs(Jobs.writing(folder.resolve(tag + "-adaptive.png"))));
    }

    @Test
    void concurrentRendersEqualTheirSingleRenders() throws Exception {
        List<RenderJob> alone = renders("alone");
        for (RenderJob job : alone) {
            JobRun.of(job).result();
        }
        List<RenderJob> together = renders("together");
        List<JobRun> runs = runAtOnce(together);
        for (int i = 0; i < together.size(); i++) {
            assertEquals(1, runs.get(i).results().size(), runs.get(i).err());
            byte[] single = Files.readAllBytes(alone.get(i).outputs().image());
            byte[] concurrent = Files.readAllBytes(together.get(i).outputs().image());
            assertArrayEquals(single, concurrent, "render " + i + " differs when run beside the others");
        }
    }

    @Test
    void brokenScenesLoadingBesideARenderFailAlone() throws Exception {
        Path broken = folder.resolve("broken.sc");
        // Sunflow reports this through its static log (a warning), not through the parser: the case where
        // one render's capture could see another's messages.
        Files.writeString(broken, "image { resolution 32 24 }\nshader { name s type nosuchtype }\n");
        Path good = folder.resolve("good.png");
        RenderJob render = RenderJob.of(TEXTURED_INCLUDE).withImage(Jobs.image(128, 96, 0, 2).withThreads(1))
            .withPolicy(Jobs.policy(Policies.FULL)).withOutputs(Jobs.writing(good));
        RenderJob load = RenderJob.of(broken).withImage(Jobs.quiet()).withOutputs(Jobs.writing(folder.resolve("never.png")));
        ExecutorService pool = Executors.newFixedThreadPool(2);
        try {
            Future<JobRun> goodRun = pool.submit(() -> {
                for (int i = 0; i < 20; i++) {
                    org.lass.scene.SceneLoader.load(TEXTURED_INCLUDE);
                }
                return JobRun.of(render);
            });
            // Broken loads all through the good render: each reports its own error, the render none of them.
            Future<List<RuntimeException>> brokenRuns = pool.submit(() -> {
                List<RuntimeException> failures = new ArrayList<>();
                while (!goodRun.isDone() && failures.size() < 400) {
                    failures.add(assertThrows(RuntimeException.class, () -> JobRun.of(load)));
                }
                return failures;
            });
            JobRun r = goodRun.get(120, TimeUnit.SECONDS);
            assertEquals(1, r.results().size(), r.err());
            List<RuntimeException> runs = brokenRuns.get(120, TimeUnit.SECONDS);
            assertTrue(runs.size() >= 2, "the broken loads did not overlap the render: " + runs.size());
            for (RuntimeException b : runs) {
                // A failure of the scene (exit 1 on the command line), not a usage error.
                assertFalse(b instanceof UsageException, b.toString());
                assertTrue(String.valueOf(b.getMessage()).contains("Unrecognized shader type: nosuchtype"), b.toString());
            }
        } finally {
            pool.shutdownNow();
        }
        assertTrue(Files.size(good) > 0);
        assertTrue(!Files.exists(folder.resolve("never.png")));
    }

    @Test
    void standardErrorOfOtherThreadsSurvivesSceneLoads() throws Exception {
        java.io.PrintStream original = System.err;
        java.io.ByteArrayOutputStream seen = new java.io.ByteArrayOutputStream();
        System.setErr(new java.io.PrintStream(seen, true, java.nio.charset.StandardCharsets.UTF_8));
        int lines = 300;
        java.util.concurrent.atomic.AtomicInteger loadsDone = new java.util.concurrent.atomic.AtomicInteger();
        try {
            ExecutorService pool = Executors.newFixedThreadPool(2);
            try {
                java.util.concurrent.atomic.AtomicBoolean printing = new java.util.concurrent.atomic.AtomicBoolean(true);
                // Scenes load over and over for as long as the other thread prints (at least once).
                Future<?> loads = pool.submit(() -> {
                    do {
                        org.lass.scene.SceneLoader.load(TEXTURED_INCLUDE);
                        loadsDone.incrementAndGet();
                    } while (printing.get());
                });
                Future<?> printer = pool.submit(() -> {
                    for (int i = 0; i < lines; i++) {
                        System.err.println("line " + i + " of another thread");
                        java.util.concurrent.locks.LockSupport.parkNanos(200_000);
                    }
                    printing.set(false);
                });
                printer.get(120, TimeUnit.SECONDS);
                loads.get(120, TimeUnit.SECONDS);
            } finally {
                pool.shutdownNow();
            }
        } finally {
            System.err.flush();
            System.setErr(original);
        }
        String text = seen.toString(java.nio.charset.StandardCharsets.UTF_8);
        long printed = text.lines().filter(l -> l.endsWith(" of another thread")).count();
        int last = -1;
        for (String l : text.lines().filter(l -> l.endsWith(" of another thread")).toList()) {
            last = Integer.parseInt(l.split(" ")[1]);
        }
        assertTrue(loadsDone.get() >= 2, "the loads did not overlap the printing: " + loadsDone.get());
        assertEquals(lines, printed, "lines printed to standard error by another thread were lost");
        assertEquals(lines - 1, last, "the last line");
    }

    private static List<JobRun> runAtOnce(List<RenderJob> jobs) throws Exception {
        CyclicBarrier start = new CyclicBarrier(jobs.size());
        ExecutorService pool = Executors.newFixedThreadPool(jobs.size());
        try {
            List<Future<JobRun>> futures = new ArrayList<>();
            for (RenderJob job : jobs) {
                futures.add(pool.submit(() -> {
                    start.await();
                    return JobRun.of(job);
                }));
            }
            List<JobRun> runs = new ArrayList<>();
            for (Future<JobRun> f : futures) {
                runs.add(f.get(120, TimeUnit.SECONDS));
            }
            return runs;
        } finally {
            pool.shutdownNow();
        }
    }
}
