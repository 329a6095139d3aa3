package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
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

/**
 * Several renders in one JVM at once, as Spark runs tasks in one executor: each image equals the
 * same render made alone, byte for byte, and a broken scene loading beside a render fails alone.
 */
class ConcurrentRendersTest {
    static final String TEXTURED_INCLUDE = MainTest.PROJECT.resolve("scenes/include_textured.sc").toString();
    static final String MODEL = MainTest.PROJECT.resolve("models/textured_plane-j48-t0.1.model").toString();

    @TempDir
    Path folder;

    private String[][] renders(String tag) {
        return new String[][] {
            {"render", TEXTURED_INCLUDE, "--policy", "contrast", "-resolution", "96", "72", "-threads", "2", "-v", "0",
                "-o", folder.resolve(tag + "-contrast.png").toString()},
            {"render", MainTest.EDGES, "-aa", "0", "2", "-filter", "mitchell", "-resolution", "96", "72", "-threads", "2",
                "-v", "0", "-o", folder.resolve(tag + "-stock.png").toString()},
            {"render", TEXTURED_INCLUDE, "--adaptive", MODEL, "-resolution", "96", "72", "-threads", "1", "-v", "0",
                "-o", folder.resolve(tag + "-adaptive.png").toString()},
        };
    }

    @Test
    void concurrentRendersEqualTheirSingleRenders() throws Exception {
        String[][] alone = renders("alone");
        for (String[] args : alone) {
            CliRun r = MainTest.run(args);
            assertEquals(0, r.code(), r.err());
        }
        String[][] together = renders("together");
        List<CliRun> runs = runAtOnce(together);
        for (int i = 0; i < together.length; i++) {
            assertEquals(0, runs.get(i).code(), runs.get(i).err());
            byte[] single = Files.readAllBytes(Path.of(alone[i][alone[i].length - 1]));
            byte[] concurrent = Files.readAllBytes(Path.of(together[i][together[i].length - 1]));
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
        String[] render = {"render", TEXTURED_INCLUDE, "--policy", "full", "-aa", "0", "2", "-resolution", "128", "96",
            "-threads", "1", "-v", "0", "-o", good.toString()};
        String[] load = {"render", broken.toString(), "-v", "0", "-o", folder.resolve("never.png").toString()};
        ExecutorService pool = Executors.newFixedThreadPool(2);
        try {
            Future<CliRun> goodRun = pool.submit(() -> {
                for (int i = 0; i < 20; i++) {
                    org.lass.scene.SceneLoader.load(Path.of(TEXTURED_INCLUDE));
                }
                return MainTest.run(render);
            });
            // Broken loads all through the good render: each reports its own error, the render none of them.
            Future<List<CliRun>> brokenRuns = pool.submit(() -> {
                List<CliRun> runs = new ArrayList<>();
                while (!goodRun.isDone() && runs.size() < 400) {
                    runs.add(MainTest.run(load));
                }
                return runs;
            });
            CliRun r = goodRun.get(120, TimeUnit.SECONDS);
            assertEquals(0, r.code(), r.err());
            List<CliRun> runs = brokenRuns.get(120, TimeUnit.SECONDS);
            assertTrue(runs.size() >= 2, "the broken loads did not overlap the render: " + runs.size());
            for (CliRun b : runs) {
                assertEquals(1, b.code(), b.err());
                assertTrue(b.err().contains("Unrecognized shader type: nosuchtype"), b.err());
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
                        org.lass.scene.SceneLoader.load(Path.of(TEXTURED_INCLUDE));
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

    private static List<CliRun> runAtOnce(String[][] commands) throws Exception {
        CyclicBarrier start = new CyclicBarrier(commands.length);
        ExecutorService pool = Executors.newFixedThreadPool(commands.length);
        try {
            List<Future<CliRun>> futures = new ArrayList<>();
            for (String[] args : commands) {
                futures.add(pool.submit(() -> {
                    start.await();
                    return MainTest.run(args);
                }));
            }
            List<CliRun> runs = new ArrayList<>();
            for (Future<CliRun> f : futures) {
                runs.add(f.get(120, TimeUnit.SECONDS));
            }
            return runs;
        } finally {
            pool.shutdownNow();
        }
    }
}
