package org.lass.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.metrics.ImageIo;

/**
 * The real window, on an X server: Surefire runs headless, so a child JVM opens the window
 * ({@link PreviewScreenshotMain}), renders a small scene, screenshots the image area with
 * {@code java.awt.Robot} in the image view and in the samples heatmap view, closes the window
 * and must then end by itself (no thread left behind). Uses {@code DISPLAY} when set, else starts
 * its own Xvfb (installing it with apt-get when running as root), else skips.
 */
class PreviewWindowTest {
    private static final long CHILD_TIMEOUT_SECONDS = 60;

    private static Process xvfb;
    private static String display;

    @TempDir
    Path folder;

    @BeforeAll
    static void findOrStartDisplay() throws Exception {
        String existing = System.getenv("DISPLAY");
        if (existing != null && !existing.isBlank()) {
            display = existing;
            return;
        }
        Path binary = findXvfb();
        if (binary == null) {
            installXvfb();
            binary = findXvfb();
        }
        Assumptions.assumeTrue(binary != null,
                "no DISPLAY and no Xvfb (not in PATH or /usr/bin, and apt-get install xvfb was not possible)");
        for (int number = 91; number < 160 && xvfb == null; number++) {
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
                xvfb = p;
                display = ":" + number;
            } else {
                p.destroyForcibly().waitFor(5, TimeUnit.SECONDS);
            }
        }
        Assumptions.assumeTrue(xvfb != null, "Xvfb " + binary + " would not start on any display :91..:159");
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

    /** apt-get install xvfb, as root or through password-less sudo; quietly gives up otherwise. */
    private static void installXvfb() {
        List<String> command = new ArrayList<>();
        if (!"root".equals(System.getProperty("user.name"))) {
            command.addAll(List.of("sudo", "-n"));
        }
        command.addAll(List.of("apt-get", "install", "-y", "-q", "xvfb"));
        try {
            Process p = new ProcessBuilder(command).redirectErrorStream(true)
                    .redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
            if (!p.waitFor(180, TimeUnit.SECONDS)) {
                p.destroyForcibly();
            }
        } catch (IOException e) {
            // No apt-get or sudo: the caller skips.
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    @AfterAll
    static void stopXvfb() throws InterruptedException {
        if (xvfb != null) {
            xvfb.destroy();
            if (!xvfb.waitFor(5, TimeUnit.SECONDS)) {
                xvfb.destroyForcibly().waitFor(5, TimeUnit.SECONDS);
            }
            xvfb = null;
        }
    }

    /** Runs the screenshot main in a child JVM on the display; returns its output. */
    private String runChild(Path scene, Path out, String... extra) throws Exception {
        Path log = folder.resolve("child-" + out.getFileName() + ".log");
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> command = new ArrayList<>(List.of(java, "-Xmx512m", "-Djava.awt.headless=false",
                "-cp", System.getProperty("java.class.path"), PreviewScreenshotMain.class.getName(),
                scene.toString(), out.toString(), "-resolution", "64", "48", "-aa", "0", "2", "-threads", "2"));
        command.addAll(List.of(extra));
        ProcessBuilder builder = new ProcessBuilder(command);
        builder.environment().put("DISPLAY", display);
        builder.redirectErrorStream(true).redirectOutput(log.toFile());
        Process child = builder.start();
        if (!child.waitFor(CHILD_TIMEOUT_SECONDS, TimeUnit.SECONDS)) {
            child.destroyForcibly().waitFor(5, TimeUnit.SECONDS);
            fail("the preview JVM did not end within " + CHILD_TIMEOUT_SECONDS + " s after closing its window"
                    + " (a thread left running?); output:\n" + read(log));
        }
        assertEquals(0, child.exitValue(), "preview JVM failed; output:\n" + read(log));
        return read(log);
    }

    /** The image area shows the display buffer at 1:1, and the heatmap view what the model drew. */
    private static void checkScreenshots(Path out) throws IOException {
        BufferedImage rendered = ImageIo.readImage(out.resolve("rendered.png"));
        BufferedImage shot = ImageIo.readImage(out.resolve("screen-image.png"));
        assertEquals(64, rendered.getWidth());
        assertEquals(48, rendered.getHeight());
        assertEquals(rendered.getWidth(), shot.getWidth());
        assertEquals(rendered.getHeight(), shot.getHeight());
        Difference image = Difference.of(shot, rendered);
        // At 1:1 without interpolation on a 24-bit X server the screen holds the very bytes; the
        // bounds leave room for a colour-managed or 16-bit screen, not for scaling or an offset
        // (a one-pixel shift of this image leaves only about 95% of pixels within 8/255).
        assertTrue(image.meanAbs < 2.0 / 255, "mean abs difference " + image.meanAbs * 255 + "/255");
        assertTrue(image.fractionWithin8 >= 0.99, "pixels within 8/255: " + image.fractionWithin8);

        BufferedImage heatmapShot = ImageIo.readImage(out.resolve("screen-heatmap.png"));
        BufferedImage heatmapView = ImageIo.readImage(out.resolve("view-heatmap.png"));
        assertEquals(heatmapView.getWidth(), heatmapShot.getWidth());
        assertEquals(heatmapView.getHeight(), heatmapShot.getHeight());
        Difference heatmap = Difference.of(heatmapShot, heatmapView);
        assertTrue(heatmap.meanAbs < 2.0 / 255, "heatmap on screen vs model: " + heatmap.meanAbs * 255 + "/255");
        assertTrue(heatmap.fractionWithin8 >= 0.99, "heatmap pixels within 8/255: " + heatmap.fractionWithin8);
        Difference changed = Difference.of(heatmapShot, rendered);
        assertTrue(changed.meanAbs > 20.0 / 255, "the heatmap view should look unlike the image, mean abs difference "
                + changed.meanAbs * 255 + "/255");
        assertTrue(Files.size(out.resolve("window-heatmap.png")) > 0);
    }

    @Test
    void windowShowsTheRenderAtOneToOneAndTheHeatmapView() throws Exception {
        Path scene = GuiTestScenes.spheres(folder, 64, 48, 0, 0);
        Path out = Files.createDirectories(folder.resolve("own"));
        String output = runChild(scene, out, "--view", "samples");
        assertTrue(output.contains("status: done"), output);
        checkScreenshots(out);
    }

    @Test
    void attachedWindowShowsACallersRenderAndTheErrorView() throws Exception {
        Path scene = GuiTestScenes.spheres(folder, 64, 48, 0, 0);
        Path out = Files.createDirectories(folder.resolve("attached"));
        BufferedImage grey = new BufferedImage(64, 48, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < 48; y++) {
            for (int x = 0; x < 64; x++) {
                grey.setRGB(x, y, 0x808080);
            }
        }
        Path reference = folder.resolve("grey.png");
        ImageIo.writePng(grey, reference);
        String output = runChild(scene, out, "--attached", "--reference", reference.toString(), "--view", "error");
        assertTrue(output.contains("status: done"), output);
        assertTrue(output.contains("PSNR"), output);
        checkScreenshots(out);
        // What the caller's own display captured is what the window shows.
        Difference same = Difference.of(ImageIo.readImage(out.resolve("captured.png")),
                ImageIo.readImage(out.resolve("rendered.png")));
        assertEquals(0, same.meanAbs);
    }

    /** Per-channel absolute differences over the area both images share (top-left aligned). */
    private record Difference(double meanAbs, double fractionWithin8) {
        static Difference of(BufferedImage a, BufferedImage b) {
            int w = Math.min(a.getWidth(), b.getWidth());
            int h = Math.min(a.getHeight(), b.getHeight());
            long sum = 0;
            long within = 0;
            for (int y = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    int p = a.getRGB(x, y);
                    int q = b.getRGB(x, y);
                    int worst = 0;
                    for (int shift = 0; shift <= 16; shift += 8) {
                        int d = Math.abs(((p >> shift) & 0xff) - ((q >> shift) & 0xff));
                        sum += d;
                        worst = Math.max(worst, d);
                    }
                    if (worst <= 8) {
                        within++;
                    }
                }
            }
            return new Difference(sum / (3.0 * w * h * 255), (double) within / ((long) w * h));
        }
    }

    private static String read(Path log) throws IOException {
        return Files.exists(log) ? Files.readString(log, StandardCharsets.UTF_8) : "(no output)";
    }
}
