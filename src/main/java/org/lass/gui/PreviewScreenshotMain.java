package org.lass.gui;

import java.awt.AWTException;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.lass.metrics.ImageBuffer;
import org.lass.metrics.ImageIo;
import org.lass.sampling.LassSampler;
import org.lass.sampling.RenderSession;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.RenderStats;
import org.lass.scene.Renderer;
import org.lass.scene.SceneLoader;
import org.lass.scene.SceneSettings;

/**
 * Opens the preview window on a scene, renders it, and takes screenshots with {@link Robot}: the
 * image area in the image view ({@code screen-image.png}), the rendered image from the display
 * buffer ({@code rendered.png}), the whole window ({@code window-image.png}), then in a heatmap
 * view the image area ({@code screen-heatmap.png}), the model's view image ({@code view-heatmap.png})
 * and the whole window ({@code window-heatmap.png}). Then it closes the window and
 * returns without {@code System.exit}, so the JVM ending on its own shows that no thread was
 * left behind. With {@code --attached} the render runs on the main thread through
 * {@link PreviewWindow#attach} (as {@code lass render --preview} would) and what the caller's
 * display captured is written as {@code captured.png}. Used by the real-window test and for the screenshots in {@code docs/}.
 *
 * <pre>
 * PreviewScreenshotMain SCENE OUTDIR [-resolution W H] [-aa MIN MAX] [--policy NAME]
 *                       [--view samples|levels|error] [--reference FILE] [-threads N] [--attached]
 * </pre>
 * Exit code 0 on success; on failure a one-line message and a non-zero exit.
 */
public final class PreviewScreenshotMain {
    private static final long RENDER_TIMEOUT_MILLIS = 120_000;
    private static final long SETTLE_MILLIS = 300;

    private PreviewScreenshotMain() {
    }

    public static void main(String[] args) throws Exception {
        try {
            run(args);
        } catch (IllegalArgumentException | IllegalStateException | IOException | AWTException e) {
            System.err.println("preview-screenshot: error: " + PreviewRenderer.oneLine(e));
            System.exit(1);
        }
    }

    private static void run(String[] args) throws Exception {
        List<String> positional = new ArrayList<>();
        int[] resolution = null;
        int[] aa = null;
        Integer threads = null;
        String policy = "contrast";
        PreviewModel.View view = PreviewModel.View.SAMPLES;
        Path referencePath = null;
        boolean attached = false;
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "-resolution" -> resolution = new int[] {parse(args, ++i), parse(args, ++i)};
                case "-aa" -> aa = new int[] {parse(args, ++i), parse(args, ++i)};
                case "-threads" -> threads = parse(args, ++i);
                case "--policy" -> policy = value(args, ++i);
                case "--reference" -> referencePath = Path.of(value(args, ++i));
                case "--attached" -> attached = true;
                case "--view" -> view = PreviewModel.View.valueOf(value(args, ++i).toUpperCase(Locale.ROOT));
                default -> positional.add(args[i]);
            }
        }
        if (positional.size() != 2) {
            throw new IllegalArgumentException("usage: PreviewScreenshotMain SCENE OUTDIR [options]");
        }
        Path scene = Path.of(positional.get(0));
        Path out = Path.of(positional.get(1));
        ImageBuffer reference = referencePath == null ? null : ImageIo.readBuffer(referencePath);

        PreviewWindow.requireDisplay();
        Robot robot = new Robot();
        PreviewRequest request = new PreviewRequest(scene, PolicyChoice.named(policy, PolicyChoice.DEFAULT_THRESHOLD),
                resolution, aa, threads);
        String referenceName = referencePath == null ? null : referencePath.getFileName().toString();
        PreviewWindow window = attached ? renderAttached(request, out, reference, referenceName)
                : PreviewWindow.open(request, null, reference, referenceName);
        try {
            if (!window.awaitRender(RENDER_TIMEOUT_MILLIS)) {
                throw new IllegalStateException("the render did not finish within " + RENDER_TIMEOUT_MILLIS + " ms");
            }
            PreviewModel model = window.model();
            if (model.state() != PreviewModel.RenderState.DONE) {
                throw new IllegalStateException("the render ended as " + model.state() + ": " + model.statusText());
            }
            window.fitToView();
            settle(robot);
            ImageIo.writePng(model.displayImage(), out.resolve("rendered.png"));
            ImageIo.writePng(capture(robot, window.viewAreaOnScreen()), out.resolve("screen-image.png"));
            ImageIo.writePng(capture(robot, window.windowOnScreen()), out.resolve("window-image.png"));

            window.setView(view);
            window.fitToView();
            settle(robot);
            ImageIo.writePng(model.viewImage(), out.resolve("view-heatmap.png"));
            ImageIo.writePng(capture(robot, window.viewAreaOnScreen()), out.resolve("screen-heatmap.png"));
            ImageIo.writePng(capture(robot, window.windowOnScreen()), out.resolve("window-heatmap.png"));
            System.out.println("status: " + model.statusText());
        } finally {
            window.close();
        }
        if (!window.awaitClosed(30_000)) {
            throw new IllegalStateException("the window did not close within 30 s");
        }
        System.out.println("screenshots written to " + out);
    }

    /**
     * Renders as a command-line render with {@code --preview} would: the caller's own session and
     * render call, the window only attached; writes what the caller's display captured as
     * {@code captured.png}.
     */
    private static PreviewWindow renderAttached(PreviewRequest request, Path out, ImageBuffer reference,
            String referenceName) throws IOException {
        LassSampler.register();
        LoadedScene scene = SceneLoader.load(request.scene());
        scene.apply(request.renderOptions());
        SceneSettings settings = scene.settings();
        RenderSession session = new RenderSession(request.policy().policyName(),
                request.policy().factory(settings.aaMin(), settings.aaMax())).register();
        scene.apply(new RenderOptions().parameter(RenderSession.OPTION, session.id()));
        PreviewWindow window = PreviewWindow.attach(request.scene().toString(), session, reference, referenceName);
        CapturingDisplay display = new CapturingDisplay(window.display());
        try {
            RenderStats stats = Renderer.render(scene, display);
            window.renderFinished(stats);
        } catch (RuntimeException e) {
            window.renderFailed(PreviewRenderer.oneLine(e));
        } finally {
            session.unregister();
        }
        ImageBuffer captured = ImageBuffer.linear(display.width(), display.height());
        float[] rgb = display.rgbPixels();
        for (int p = 0; p < display.width() * display.height(); p++) {
            captured.setRgb(p % display.width(), p / display.width(), rgb[3 * p], rgb[3 * p + 1], rgb[3 * p + 2]);
        }
        ImageIo.writePng(captured.toDisplayImage(), out.resolve("captured.png"));
        return window;
    }

    private static BufferedImage capture(Robot robot, Rectangle area) {
        if (area.width <= 0 || area.height <= 0) {
            throw new IllegalStateException("the image area is empty: " + area);
        }
        return robot.createScreenCapture(area);
    }

    /** Lets Swing process pending repaints and the X server draw them. */
    private static void settle(Robot robot) throws InterruptedException {
        robot.waitForIdle();
        Thread.sleep(SETTLE_MILLIS);
        robot.waitForIdle();
    }

    private static int parse(String[] args, int i) {
        String text = value(args, i);
        try {
            return Integer.parseInt(text);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("expected a whole number, got \"" + text + "\"");
        }
    }

    private static String value(String[] args, int i) {
        if (i >= args.length) {
            throw new IllegalArgumentException("option " + args[i - 1] + " needs a value");
        }
        return args[i];
    }
}
