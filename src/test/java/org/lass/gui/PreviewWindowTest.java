package org.lass.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.image.ImageIo;
import org.lass.render.RenderJob;
import org.lass.sampling.Policies;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;

/**
 * The real window, on an X server: Surefire runs headless, so a child JVM opens the window
 * ({@link PreviewScreenshotMain}), renders a small scene, screenshots the image area with
 * {@code java.awt.Robot} in the image view and in the samples heatmap view, closes the window
 * and must then end by itself (no thread left behind). Uses {@code DISPLAY} when set, else starts
 * its own Xvfb, else skips ({@link TestDisplay}). The documentation's pictures are the same tour on
 * the demo scene, written by {@link PreviewScreenshots}. Installing Xvfb is not a test's job: {@code ./lass test} (and so
 * {@code .ci/run}) installs it when it can, and lists a skipped test with its reason.
 */
class PreviewWindowTest {
    private static final long CHILD_TIMEOUT_SECONDS = 60;

    private static TestDisplay screen;

    @TempDir
    Path folder;

    @BeforeAll
    static void findOrStartDisplay() throws Exception {
        screen = TestDisplay.find();
    }

    /**
     * Skips each test, not the class: Surefire leaves a class skipped in {@code @BeforeAll} out of
     * its report, so the skip would not be seen.
     */
    @BeforeEach
    void needsADisplay() {
        Assumptions.assumeTrue(screen.unavailable == null, screen.unavailable);
    }

    @AfterAll
    static void stopXvfb() throws InterruptedException {
        if (screen != null) {
            screen.close();
            screen = null;
        }
    }

    /** Runs the screenshot main in a child JVM on the display; returns its output. */
    private String runChild(Path scene, Path out, String... extra) throws Exception {
        List<String> args = new ArrayList<>(List.of("-resolution", "64", "48", "-aa", "0", "2", "-threads", "2"));
        args.addAll(List.of(extra));
        return runChildWith(scene, out, args);
    }

    private String runChildWith(Path scene, Path out, List<String> extra) throws Exception {
        return runChildWith(scene, out, extra, false);
    }

    /** With {@code asLauncher}, Java starts headless as the lass launcher starts it; the preview must turn that off. */
    private String runChildWith(Path scene, Path out, List<String> extra, boolean asLauncher) throws Exception {
        return screen.runScreenshotMain(scene, out, extra, asLauncher, folder.resolve("child-" + out.getFileName() + ".log"),
                CHILD_TIMEOUT_SECONDS);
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

    /**
     * The user's tour: open a scene into the editor, change the red sphere's colour, Build,
     * Render, fit, a broken line (Build names it, the image stays), compare with the full policy
     * side by side and as a wipe, inspect a pixel, Save As. Every screenshot is checked against
     * the rendered images mapped through the zoom the window reports, pixel by pixel; the render
     * against a command-line render of the saved, edited scene.
     */
    @Test
    void tourEditBuildRenderFitCompareInspect() throws Exception {
        Path scene = GuiTestScenes.spheres(folder, 96, 64, 0, 2);
        Path out = Files.createDirectories(folder.resolve("tour"));
        String output = runChildWith(scene, out, List.of("--tour", "--edit", "diff 0.8 0.2 0.15", "diff 0.15 0.8 0.2",
                "--compare", "full", "--inspect", "20", "30", "-threads", "2", "--window", "1000", "700"), true);
        assertTrue(output.contains("status: done"), output);
        assertTrue(output.contains("empty editor at start: true"), "a window without a scene opens an empty editor");

        // The render is the edited text's: equal to a command-line render of the saved scene.
        Path edited = out.resolve("edited.sc");
        assertTrue(Files.readString(edited).contains("diff 0.15 0.8 0.2"));
        Path cli = folder.resolve("cli.png");
        JobRun.of(RenderJob.of(edited).withImage(Jobs.quiet().withThreads(2))
            .withPolicy(Jobs.policy(Policies.CONTRAST)).withOutputs(Jobs.writing(cli))).result();
        BufferedImage rendered = ImageIo.readImage(out.resolve("rendered.png"));
        assertEquals(0, Difference.of(ImageIo.readImage(cli), rendered).meanAbs, "the window rendered the edit");
        int centre = rendered.getRGB(31, 29);
        assertTrue(((centre >> 8) & 0xff) > ((centre >> 16) & 0xff), "the left sphere turned green");

        // Fit: the image area shows the render scaled to fit, each screen pixel the image pixel under its centre.
        checkZoomed(out, "tour-fit", rendered);
        assertTrue(scaleOf(out, "tour-fit") > 2, "a 96x64 image fits a 1000x700 window at more than 2x");

        // A parse error: the line is named and highlighted, and the last good render stays on screen.
        assertTrue(output.contains("broken line: 3, highlighted line: 3"), output);
        assertTrue(output.matches("(?s).*build error: .*line 3.*"), output);
        assertTrue(output.contains("console: build failed at line 3: "), output);
        assertEquals(0, Difference.of(ImageIo.readImage(out.resolve("tour-error.png")),
                ImageIo.readImage(out.resolve("tour-fit.png"))).meanAbs);

        // Compare: A (contrast) and B (full) side by side, built here from the two renders.
        BufferedImage b = ImageIo.readImage(out.resolve("rendered-b.png"));
        BufferedImage sideBySide = new BufferedImage(96 * 2 + CompareModel.GAP, 64, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < 64; y++) {
            for (int x = 0; x < sideBySide.getWidth(); x++) {
                int rgb = x < 96 ? rendered.getRGB(x, y) : x >= 96 + CompareModel.GAP
                        ? b.getRGB(x - 96 - CompareModel.GAP, y) : ImagePanel.BACKGROUND;
                sideBySide.setRGB(x, y, rgb);
            }
        }
        checkZoomed(out, "tour-compare", sideBySide);
        assertTrue(output.contains("compare: A contrast: done") && output.contains("B full: done"), output);
        // The wipe (samples view) on screen is the picture the compare model composed.
        checkZoomed(out, "tour-wipe", ImageIo.readImage(out.resolve("tour-wipe-picture.png")));

        String inspected = Files.readString(out.resolve("tour-inspect.txt"));
        assertTrue(inspected.startsWith("pixel (20, 30)"), inspected);
        assertTrue(inspected.contains("level 0 node") && inspected.contains("oracle: score"), inspected);
        for (String doc : List.of("doc-editor.png", "doc-compare.png", "doc-inspector.png")) {
            assertTrue(ImageIo.readImage(out.resolve(doc)).getWidth() >= 900, doc);
        }
    }

    static double[] zoomOf(Path out, String name) throws IOException {
        String[] parts = Files.readString(out.resolve(name + ".zoom")).trim().split(" ");
        double[] v = new double[parts.length];
        for (int i = 0; i < parts.length; i++) {
            v[i] = Double.parseDouble(parts[i]);
        }
        return v;
    }

    private static double scaleOf(Path out, String name) throws IOException {
        return zoomOf(out, name)[0];
    }

    /**
     * The screenshot NAME.png against {@code picture} drawn with the zoom in NAME.zoom: screen
     * pixel (sx, sy) shows picture pixel floor((s + 0.5 - offset) / scale), else the background.
     */
    static void checkZoomed(Path out, String name, BufferedImage picture) throws IOException {
        double[] z = zoomOf(out, name);
        BufferedImage shot = ImageIo.readImage(out.resolve(name + ".png"));
        assertEquals((int) z[3], shot.getWidth(), name);
        assertEquals((int) z[4], shot.getHeight(), name);
        BufferedImage expected = new BufferedImage(shot.getWidth(), shot.getHeight(), BufferedImage.TYPE_INT_RGB);
        int inside = 0;
        for (int sy = 0; sy < shot.getHeight(); sy++) {
            double iy = Math.floor((sy + 0.5 - z[2]) / z[0]);
            for (int sx = 0; sx < shot.getWidth(); sx++) {
                double ix = Math.floor((sx + 0.5 - z[1]) / z[0]);
                boolean in = ix >= 0 && iy >= 0 && ix < picture.getWidth() && iy < picture.getHeight();
                expected.setRGB(sx, sy, in ? picture.getRGB((int) ix, (int) iy) : ImagePanel.BACKGROUND);
                inside += in ? 1 : 0;
            }
        }
        assertTrue(inside > shot.getWidth() * shot.getHeight() / 4, name + ": the picture covers the area");
        Difference d = Difference.of(shot, expected);
        assertTrue(d.meanAbs < 2.0 / 255, name + ": mean abs difference " + d.meanAbs * 255 + "/255");
        assertTrue(d.fractionWithin8 >= 0.99, name + ": pixels within 8/255: " + d.fractionWithin8);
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
}
