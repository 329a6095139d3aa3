package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.lass.cli.Args.concat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.lass.render.RenderJob;
import org.lass.testkit.Failure;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;

/**
 * {@code lass render} in its own JVM (the command {@code ./lass} execs: {@code java ... org.lass.cli.Main},
 * on the test's class path), stopped with {@code kill -9} before, during and after writing an image,
 * and with Ctrl-C (SIGINT) during {@code -anim}: the output folder never holds anything but complete
 * images, byte-equal to the same frames rendered in this JVM; a temporary left by a {@code kill -9}
 * during a write is hidden, never matches {@code *.png}, and the next write of that image deletes it.
 */
@Timeout(value = 240, unit = TimeUnit.SECONDS)
class KilledRenderTest {
    static final String[] SIZE = {"-resolution", "480", "360", "-aa", "0", "0", "-threads", "1", "-v", "0"};
    /** edges.sc at {@link #SIZE}, typed: the frames the processes render, rendered in this JVM. */
    static final RenderJob EDGES_JOB = Jobs.of("edges.sc").withImage(Jobs.image(480, 360, 0, 0).withThreads(1));
    static final int FRAMES = 8;

    @TempDir
    static Path shared;

    /** The reference frames (every frame of edges.sc is the same image, which the test does not rely on). */
    static byte[] reference;

    @BeforeAll
    static void renderReference() throws IOException {
        Path ref = shared.resolve("ref.png");
        JobRun.of(EDGES_JOB.withOutputs(Jobs.writing(ref))).result();
        reference = Files.readAllBytes(ref);
    }

    @TempDir
    Path out;

    @TempDir
    Path logs;

    private Process start(String... args) throws IOException {
        List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
            "-Xmx256m", "-XX:TieredStopAtLevel=1", "-Djava.awt.headless=true", "-cp", System.getProperty("java.class.path"),
            "org.lass.cli.Main"));
        command.addAll(List.of(args));
        return new ProcessBuilder(command).redirectOutput(logs.resolve("out.txt").toFile())
            .redirectError(logs.resolve("err.txt").toFile()).start();
    }

    private String err() throws IOException {
        return Files.readString(logs.resolve("err.txt"), StandardCharsets.UTF_8);
    }

    private Process animation() throws IOException {
        return animation(SIZE);
    }

    private Process animation(String[] size) throws IOException {
        return start(concat(new String[] {"render", MainTest.EDGES, "-anim", "0", Integer.toString(FRAMES - 1),
            "-o", out.resolve("f.#.png").toString()}, size));
    }

    /** {@link #SIZE} with Sunflow's info lines on standard error, among them {@code Rendering ...} as a frame starts. */
    private static String[] sizeLogged() {
        String[] size = SIZE.clone();
        size[List.of(size).indexOf("-v") + 1] = "3";
        return size;
    }

    private static void kill9(Process p) throws InterruptedException {
        p.destroyForcibly();
        assertTrue(p.waitFor(30, TimeUnit.SECONDS), "kill -9 did not end the process");
        assertEquals(137, p.exitValue(), "not killed by SIGKILL");
    }

    private List<String> names() throws IOException {
        try (Stream<Path> files = Files.list(out)) {
            return files.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    private boolean temporaryExists() throws IOException {
        try (Stream<Path> files = Files.list(out)) {
            return files.anyMatch(p -> p.getFileName().toString().endsWith(".tmp"));
        }
    }

    /**
     * What a reader of the folder sees: every {@code *.png} is a complete frame equal to the
     * reference; anything else is a hidden temporary ({@code .f.NNNN.png.PID-HEX.tmp}) of the killed process.
     */
    private List<String> assertOnlyCompleteImages(long killedPid) throws IOException {
        List<String> images = new ArrayList<>();
        try (DirectoryStream<Path> png = Files.newDirectoryStream(out, "*.png")) {
            for (Path p : png) {
                assertTrue(p.getFileName().toString().matches("f\\.\\d{4}\\.png"), "not an output: " + p);
                assertArrayEquals(reference, Files.readAllBytes(p), p + " is not the complete frame");
                images.add(p.getFileName().toString());
            }
        }
        for (String name : names()) {
            if (!images.contains(name)) {
                assertTrue(name.matches("\\.f\\.\\d{4}\\.png\\." + killedPid + "-[0-9a-f]+\\.tmp"), "unexpected file " + name);
            }
        }
        return images;
    }

    @Test
    void killNineBeforeTheFirstImageLeavesNothing() throws Exception {
        Process p = animation(sizeLogged());
        // Killed the moment Sunflow says the first frame renders (the scene is loaded; its image is some
        // hundreds of milliseconds away): waited for, not guessed with a sleep.
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(120);
        while (p.isAlive() && !err().contains("Rendering ...") && System.nanoTime() < deadline) {
            Thread.sleep(1);
        }
        assertTrue(p.isAlive(), "the render ended before the kill: " + err());
        assertTrue(err().contains("Rendering ..."), "the first frame did not start in 120 s: " + err());
        assertEquals(List.of(), names(), "a file exists before the first image is complete");
        kill9(p);
        assertEquals(List.of(), names(), "the killed render left files");
    }

    @Test
    void killNineDuringAndAfterWritesLeavesOnlyCompleteImages() throws Exception {
        // During: the moment a temporary appears (the image is being encoded), kill -9 at once.
        Process p = animation();
        long pid = p.pid();
        boolean caught = false;
        while (p.isAlive()) {
            if (temporaryExists()) {
                p.destroyForcibly();
                caught = true;
                break;
            }
            Thread.onSpinWait();
        }
        kill9(p);
        assertTrue(caught, "no write was seen in " + FRAMES + " frames: " + names() + " " + err());
        List<String> images = assertOnlyCompleteImages(pid);
        assertTrue(images.size() < FRAMES, "all frames were written: the kill came too late");
        List<String> temporaries = names().stream().filter(n -> n.endsWith(".tmp")).toList();
        System.out.println("kill -9 during a write left " + names());
        // The next write of an image whose temporary a dead process left deletes it.
        if (!temporaries.isEmpty()) {
            String frame = temporaries.get(0).substring(1, ".f.NNNN.png".length());
            Path target = out.resolve(frame);
            JobRun.of(EDGES_JOB.withOutputs(Jobs.writing(target))).result();
            assertFalse(names().contains(temporaries.get(0)), "the stale temporary was not cleaned: " + names());
            assertArrayEquals(reference, Files.readAllBytes(target));
        }

        // After: once a frame is in place, kill -9 while the next one renders.
        Path afterFolder = Files.createDirectories(out.resolve("after"));
        Process q = start(concat(new String[] {"render", MainTest.EDGES, "-anim", "0", Integer.toString(FRAMES - 1),
            "-o", afterFolder.resolve("f.#.png").toString()}, SIZE));
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(120);
        while (q.isAlive() && !Files.exists(afterFolder.resolve("f.0001.png")) && System.nanoTime() < deadline) {
            Thread.sleep(5);
        }
        kill9(q);
        try (DirectoryStream<Path> png = Files.newDirectoryStream(afterFolder, "*.png")) {
            int n = 0;
            for (Path f : png) {
                assertArrayEquals(reference, Files.readAllBytes(f), f + " is not the complete frame");
                n++;
            }
            assertTrue(n >= 2 && n < FRAMES, n + " frames");
        }
    }

    @Test
    void ctrlCDuringAnAnimationKeepsTheWrittenFramesAndNamesTheStoppedOne() throws Exception {
        String ignored = Files.readAllLines(Path.of("/proc/self/status")).stream()
            .filter(l -> l.startsWith("SigIgn:")).findFirst().orElse("SigIgn: 0").substring(7).trim();
        // A child inherits an ignored SIGINT (a test JVM started in the background of a shell); then Ctrl-C cannot be tried.
        Assumptions.assumeTrue((Long.parseLong(ignored, 16) & 2) == 0, "SIGINT is ignored in this JVM, and so in its children");
        Process p = animation();
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(120);
        while (p.isAlive() && !Files.exists(out.resolve("f.0001.png")) && System.nanoTime() < deadline) {
            Thread.sleep(5);
        }
        assertTrue(p.isAlive(), "the animation ended before Ctrl-C: " + err());
        assertEquals(0, new ProcessBuilder("kill", "-INT", Long.toString(p.pid())).start().waitFor());
        assertTrue(p.waitFor(60, TimeUnit.SECONDS), "Ctrl-C did not stop the render");
        assertEquals(130, p.exitValue(), err());
        List<String> images = assertOnlyCompleteImages(p.pid());
        assertEquals(images.size(), names().size(), "a temporary is left after Ctrl-C: " + names());
        int stopped = images.size();
        assertTrue(stopped >= 2 && stopped < FRAMES, images.toString());
        for (int i = 0; i < stopped; i++) {
            assertEquals(String.format("f.%04d.png", i), images.get(i));
        }
        String line = "lass: interrupted: frame " + stopped + " of 0.." + (FRAMES - 1) + " stopped ("
            + out.resolve(String.format("f.%04d.png", stopped)) + " not written); frames 0.." + (stopped - 1) + " are complete";
        assertTrue(err().contains(line + "\n"), err());
        assertFalse(err().contains("\tat "), err());
    }

    @Test
    void anOutputThatIsAFolderIsRefusedBeforeRendering() throws IOException {
        Path probes = Files.createDirectories(out.resolve("probes"));
        for (Path target : List.of(probes, out)) {
            long t0 = System.nanoTime();
            // render edges.sc -resolution 4000 3000 -v 0 -o FOLDER, typed: refused as a failure (exit 1) in one line.
            RenderJob big = Jobs.of("edges.sc").withImage(Jobs.quiet().withResolution(4000, 3000));
            Failure refused = JobRun.failure(io -> big.withOutputs(Jobs.writing(target)).run(io.out(), io.err()));
            refused.expect(Failure.Kind.FAILURE);
            assertEquals("cannot write " + target + ": it is a folder, not an image file (name the image, e.g. "
                + target.resolve("out.png") + ")", refused.message());
            // A 4000x3000 render takes far longer: the check comes first.
            assertTrue(System.nanoTime() - t0 < TimeUnit.SECONDS.toNanos(20), "checked after rendering?");
        }
        assertEquals(List.of("probes"), names());
    }
}
