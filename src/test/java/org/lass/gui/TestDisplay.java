package org.lass.gui;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * An X server for the tests that open the real window ({@link PreviewWindowTest}, and
 * {@link PreviewScreenshots}, which writes the documentation's pictures): {@code DISPLAY} when
 * set, else an Xvfb of its own, else none, with the reason. Also runs {@link PreviewScreenshotMain}
 * in a child JVM on it: Surefire's JVM is headless, and the child must end by itself once its
 * window is closed (no thread left behind).
 */
final class TestDisplay implements AutoCloseable {
    /** The display to use ({@code :N}), or null. */
    final String display;
    /** Why there is no X server to test on, or null. */
    final String unavailable;
    private final Process xvfb;

    private TestDisplay(String display, String unavailable, Process xvfb) {
        this.display = display;
        this.unavailable = unavailable;
        this.xvfb = xvfb;
    }

    /** {@code DISPLAY}, else a new Xvfb on the first free display from :91, else none. */
    static TestDisplay find() throws IOException, InterruptedException {
        String existing = System.getenv("DISPLAY");
        if (existing != null && !existing.isBlank()) {
            return new TestDisplay(existing, null, null);
        }
        Path binary = findXvfb();
        if (binary == null) {
            return new TestDisplay(null, "no DISPLAY and no Xvfb in PATH or /usr/bin (./lass test installs xvfb when"
                + " apt-get can)", null);
        }
        for (int number = 91; number < 160; number++) {
            if (Files.exists(Path.of("/tmp/.X11-unix/X" + number)) || Files.exists(Path.of("/tmp/.X" + number + "-lock"))) {
                continue;
            }
            Process p = new ProcessBuilder(binary.toString(), ":" + number, "-screen", "0", "1280x1024x24",
                    "-nolisten", "tcp").redirectErrorStream(true).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
            Path socket = Path.of("/tmp/.X11-unix/X" + number);
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(5);
            while (p.isAlive() && !Files.exists(socket) && System.nanoTime() < deadline) {
                Thread.sleep(20);
            }
            if (p.isAlive() && Files.exists(socket)) {
                return new TestDisplay(":" + number, null, p);
            }
            p.destroyForcibly().waitFor(5, TimeUnit.SECONDS);
        }
        return new TestDisplay(null, "Xvfb " + binary + " would not start on any display :91..:159", null);
    }

    private static Path findXvfb() {
        String path = System.getenv("PATH");
        if (path != null) {
            for (String dir : path.split(File.pathSeparator)) {
                Path candidate = Path.of(dir, "Xvfb");
                if (Files.isExecutable(candidate)) {
                    return candidate;
                }
            }
        }
        Path usual = Path.of("/usr/bin/Xvfb");
        return Files.isExecutable(usual) ? usual : null;
    }

    /**
     * Runs {@code PreviewScreenshotMain SCENE OUT ARGS} in a child JVM on this display and returns
     * its output; fails when it does not end within {@code timeoutSeconds} or exits non-zero.
     *
     * @param headless start Java headless, as the lass launcher does (the preview must turn that off)
     */
    String runScreenshotMain(Path scene, Path out, List<String> args, boolean headless, Path log, long timeoutSeconds)
            throws IOException, InterruptedException {
        return runScreenshotMain(null, scene, out, args, headless, log, timeoutSeconds);
    }

    /** As {@link #runScreenshotMain(Path, Path, List, boolean, Path, long)}, in {@code directory} (null: this one's). */
    String runScreenshotMain(Path directory, Path scene, Path out, List<String> args, boolean headless, Path log,
            long timeoutSeconds) throws IOException, InterruptedException {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> command = new ArrayList<>(List.of(java, "-Xmx512m", "-Djava.awt.headless=" + headless,
                "-cp", System.getProperty("java.class.path"), PreviewScreenshotMain.class.getName(),
                scene.toString(), out.toString()));
        command.addAll(args);
        ProcessBuilder builder = new ProcessBuilder(command);
        if (directory != null) {
            builder.directory(directory.toFile());
        }
        builder.environment().put("DISPLAY", display);
        builder.redirectErrorStream(true).redirectOutput(log.toFile());
        Process child = builder.start();
        if (!child.waitFor(timeoutSeconds, TimeUnit.SECONDS)) {
            child.destroyForcibly().waitFor(5, TimeUnit.SECONDS);
            throw new AssertionError("the preview JVM did not end within " + timeoutSeconds + " s after closing its"
                    + " window (a thread left running?); output:\n" + read(log));
        }
        if (child.exitValue() != 0) {
            throw new AssertionError("preview JVM failed (exit " + child.exitValue() + "); output:\n" + read(log));
        }
        return read(log);
    }

    static String read(Path log) throws IOException {
        return Files.exists(log) ? Files.readString(log, StandardCharsets.UTF_8) : "(no output)";
    }

    /** Stops the Xvfb this started, if any. */
    @Override
    public void close() throws InterruptedException {
        if (xvfb != null) {
            xvfb.destroy();
            if (!xvfb.waitFor(5, TimeUnit.SECONDS)) {
                xvfb.destroyForcibly().waitFor(5, TimeUnit.SECONDS);
            }
        }
    }
}
