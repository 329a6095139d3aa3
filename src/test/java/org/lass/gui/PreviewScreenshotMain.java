package org.lass.gui;

import java.awt.AWTException;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.lass.image.ImageBuffer;
import org.lass.image.ImageIo;
import org.lass.render.Io;
import org.lass.render.RenderJob;
import org.lass.render.Rendered;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.RenderStats;

/**
 * Drives the preview window on a real display and takes screenshots with {@link Robot}, for the
 * real-window test and the pictures in {@code docs/preview.md}. Returns without
 * {@code System.exit}, so the JVM ending on its own shows that no thread was left behind.
 *
 * <p>Default: renders SCENE, shows it at 1:1 and writes the image area in the image view
 * ({@code screen-image.png}), the rendered image ({@code rendered.png}), the window
 * ({@code window-image.png}), then in a heatmap view {@code screen-heatmap.png},
 * {@code view-heatmap.png} and {@code window-heatmap.png}. With {@code --attached} the render runs
 * on the main thread through {@link PreviewWindow#attach} (as {@code lass render --preview}) and
 * the caller's capture is written as {@code captured.png}.
 *
 * <p>With {@code --tour}, what a user does: open SCENE into the editor, replace the text
 * {@code --edit OLD NEW} in it, Build, Render, zoom to fit ({@code tour-fit.png}, the zoom in
 * {@code tour-fit.zoom}, the picture in {@code tour-fit-picture.png}), break a line and Build
 * ({@code tour-error.png}: the last good render stays; the line in the output), compare the
 * policy with {@code --compare NAME} side by side and as a wipe ({@code tour-compare*.png}),
 * inspect pixel {@code --inspect X Y} of A (of B with {@code --inspect-b}; {@code tour-inspect.txt}),
 * Save As into OUTDIR, and whole
 * window shots for the documentation ({@code doc-editor.png}, {@code doc-compare.png},
 * {@code doc-inspector.png}).
 *
 * <pre>
 * PreviewScreenshotMain SCENE OUTDIR [-resolution W H] [-aa MIN MAX] [--policy NAME]
 *                       [--view samples|levels|error] [--reference FILE] [-threads N] [--attached]
 *                       [--tour --edit OLD NEW --compare NAME --inspect X Y [--inspect-b]] [--window W H]
 * </pre>
 * Exit code 0 on success; on failure a one-line message and a non-zero exit.
 */
public final class PreviewScreenshotMain {
    private static final long RENDER_TIMEOUT_MILLIS = 600_000;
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
        int[] window = null;
        Integer threads = null;
        String policy = "contrast";
        String comparePolicy = "full";
        String[] edit = null;
        int[] inspect = {0, 0};
        PreviewViews.ViewKind view = PreviewViews.ViewKind.SAMPLES;
        Path referencePath = null;
        boolean attached = false;
        boolean tour = false;
        boolean inspectB = false;
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "-resolution" -> resolution = new int[] {parse(args, ++i), parse(args, ++i)};
                case "-aa" -> aa = new int[] {parse(args, ++i), parse(args, ++i)};
                case "-threads" -> threads = parse(args, ++i);
                case "--window" -> window = new int[] {parse(args, ++i), parse(args, ++i)};
                case "--policy" -> policy = value(args, ++i);
                case "--compare" -> comparePolicy = value(args, ++i);
                case "--edit" -> edit = new String[] {value(args, ++i), value(args, ++i)};
                case "--inspect" -> inspect = new int[] {parse(args, ++i), parse(args, ++i)};
                case "--reference" -> referencePath = Path.of(value(args, ++i));
                case "--attached" -> attached = true;
                case "--tour" -> tour = true;
                case "--inspect-b" -> inspectB = true;
                case "--view" -> view = PreviewViews.ViewKind.valueOf(value(args, ++i).toUpperCase(Locale.ROOT));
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
        PreviewRequest request = new PreviewRequest(scene, choice(policy), resolution, aa, threads);
        String referenceName = referencePath == null ? null : referencePath.getFileName().toString();
        PreviewDriver shown;
        if (attached) {
            shown = renderAttached(request, out, reference, referenceName);
        } else if (tour) {
            shown = PreviewWindow.open(null, request, reference, referenceName).driver();
        } else {
            shown = PreviewWindow.open(request, null, reference, referenceName).driver();
        }
        try {
            if (window != null) {
                shown.setWindowSize(window[0], window[1]);
            }
            if (tour) {
                tour(shown, robot, scene, out, edit, choice(comparePolicy), inspect, inspectB);
            } else {
                views(shown, robot, out, view);
            }
        } finally {
            shown.close();
        }
        if (!shown.awaitClosed(30_000)) {
            throw new IllegalStateException("the window did not close within 30 s");
        }
        System.out.println("screenshots written to " + out);
    }

    private static PreviewChoice choice(String name) {
        return switch (name) {
            case "learn" -> PreviewChoice.learn();
            case PreviewChoice.IPR -> PreviewChoice.ipr();
            default -> PreviewChoice.named(name);
        };
    }

    private static void awaitDone(PreviewDriver window, PreviewModel model) throws InterruptedException {
        if (!window.awaitRender(RENDER_TIMEOUT_MILLIS)) {
            throw new IllegalStateException("the render did not finish within " + RENDER_TIMEOUT_MILLIS + " ms");
        }
        if (model.state() != PreviewModel.RenderState.DONE) {
            throw new IllegalStateException("the render ended as " + model.state() + ": " + model.statusText());
        }
    }

    /** The image view at 1:1, then a heatmap view. */
    private static void views(PreviewDriver window, Robot robot, Path out, PreviewViews.ViewKind view) throws Exception {
        awaitDone(window, window.model());
        PreviewModel model = window.model();
        window.zoomActual();
        settle(robot);
        ImageIo.writePng(model.displayImage(), out.resolve("rendered.png"));
        ImageIo.writePng(capture(robot, window.viewAreaOnScreen()), out.resolve("screen-image.png"));
        ImageIo.writePng(capture(robot, window.windowOnScreen()), out.resolve("window-image.png"));

        window.setView(view);
        window.zoomActual();
        settle(robot);
        ImageIo.writePng(model.views().image(), out.resolve("view-heatmap.png"));
        ImageIo.writePng(capture(robot, window.viewAreaOnScreen()), out.resolve("screen-heatmap.png"));
        ImageIo.writePng(capture(robot, window.windowOnScreen()), out.resolve("window-heatmap.png"));
        System.out.println("status: " + model.statusText());
    }

    /** What a user does in the window, step by step (see the class comment). */
    private static void tour(PreviewDriver window, Robot robot, Path scene, Path out, String[] edit,
            PreviewChoice comparePolicy, int[] inspect, boolean inspectB) throws Exception {
        PreviewModel model = window.model();
        System.out.println("empty editor at start: " + window.editorText().isEmpty());
        window.loadEditor(scene);
        String text = window.editorText();
        if (edit != null) {
            if (!text.contains(edit[0])) {
                throw new IllegalArgumentException("the scene has no \"" + edit[0] + "\" to edit");
            }
            text = text.replace(edit[0], edit[1]);
            window.setEditorText(text);
        }
        String problem = window.build();
        if (problem != null) {
            throw new IllegalStateException("the edited scene did not build: " + problem);
        }
        window.renderCurrent();
        awaitDone(window, model);
        ImageIo.writePng(model.displayImage(), out.resolve("rendered.png"));
        window.zoomFit();
        settle(robot);
        shoot(window, robot, out, "tour-fit");
        System.out.println("status: " + model.statusText());

        // A broken line: the build names it, the editor highlights it, the image stays.
        String[] lines = text.split("\n", -1);
        int broken = Math.min(lines.length, 3);
        lines[broken - 1] = "  this is not sunflow " + lines[broken - 1];
        window.setEditorText(String.join("\n", lines));
        String error = window.build();
        settle(robot);
        System.out.println("build error: " + error);
        System.out.println("broken line: " + broken + ", highlighted line: " + window.highlightedLine());
        String console = window.console().text();
        System.out.println("console: " + console.substring(console.lastIndexOf("build failed")).lines().findFirst()
                .orElse(""));
        shoot(window, robot, out, "tour-error");
        ImageIo.writePng(capture(robot, window.windowOnScreen()), out.resolve("doc-editor.png"));
        window.setEditorText(text);

        window.compare(window.policy(), comparePolicy);
        awaitDone(window, model);
        awaitDone(window, window.modelB());
        ImageIo.writePng(window.modelB().displayImage(), out.resolve("rendered-b.png"));
        window.setCompareMode(CompareModel.Mode.SIDE_BY_SIDE);
        window.zoomFit();
        settle(robot);
        shoot(window, robot, out, "tour-compare");
        System.out.println("compare: " + window.compare().statusText());
        window.setView(PreviewViews.ViewKind.SAMPLES);
        window.setCompareMode(CompareModel.Mode.WIPE);
        window.zoomFit();
        settle(robot);
        shoot(window, robot, out, "tour-wipe");
        ImageIo.writePng(window.model().views().image(), out.resolve("tour-wipe-a.png"));
        ImageIo.writePng(window.modelB().views().image(), out.resolve("tour-wipe-b.png"));
        ImageIo.writePng(capture(robot, window.windowOnScreen()), out.resolve("doc-compare.png"));
        window.setView(PreviewViews.ViewKind.IMAGE);

        PreviewModel inspected = inspectB ? window.modelB() : model;
        if (inspectB) {
            window.setCompareMode(CompareModel.Mode.B);
        }
        PixelInspector.PixelReport report = window.inspectAndWait(inspected, inspect[0], inspect[1]);
        if (report == null) {
            throw new IllegalStateException("the inspector had nothing for pixel " + inspect[0] + "," + inspect[1]);
        }
        settle(robot);
        Files.writeString(out.resolve("tour-inspect.txt"), report.text(inspected.progress().samplesAt(inspect[0], inspect[1])));
        ImageIo.writePng(capture(robot, window.windowOnScreen()), out.resolve("doc-inspector.png"));
        window.saveSceneAs(out.resolve("edited" + (scene.toString().endsWith(".java") ? ".java" : ".sc")));
    }

    /** Writes NAME.png (the image area), NAME-picture.png (what it draws, unscaled) and NAME.zoom. */
    private static void shoot(PreviewDriver window, Robot robot, Path out, String name) throws IOException {
        ZoomState zoom = window.zoomState();
        BufferedImage picture = window.shownPicture();
        ImageIo.writePng(capture(robot, window.imageAreaOnScreen()), out.resolve(name + ".png"));
        ImageIo.writePng(picture, out.resolve(name + "-picture.png"));
        Files.writeString(out.resolve(name + ".zoom"), String.format(Locale.ROOT, "%.17g %.17g %.17g %d %d%n",
                zoom.scale(), zoom.offsetX(), zoom.offsetY(), zoom.viewWidth(), zoom.viewHeight()));
    }

    /**
     * Renders as a command-line render with {@code --preview} would: the caller's own session and
     * render call, the window only attached; writes what the caller's display captured as
     * {@code captured.png}.
     */
    private static PreviewDriver renderAttached(PreviewRequest request, Path out, ImageBuffer reference,
            String referenceName) throws IOException {
        PreviewWindow[] window = new PreviewWindow[1];
        RenderJob.Viewer viewer = (scene, session, ignored, ignoredName) -> {
            window[0] = PreviewWindow.attach(request.scene().toString(), session, reference, referenceName);
            return new RenderJob.View() {
                @Override
                public org.sunflow.core.Display display() {
                    return window[0].display();
                }

                @Override
                public void renderFailed(String message) {
                    window[0].renderFailed(message);
                }

                @Override
                public void renderFinished(RenderStats stats) {
                    window[0].renderFinished(stats);
                }

                @Override
                public void awaitClosed() {
                    // the tour closes the window itself
                }

                @Override
                public boolean waitsForClose() {
                    return false;
                }
            };
        };
        List<Rendered> frames = request.job().render(new Io(System.out, System.err), viewer, r -> { }, true);
        CapturingDisplay display = frames.get(0).image();
        ImageBuffer captured = ImageBuffer.linear(display.width(), display.height());
        float[] rgb = display.rgbPixels();
        for (int p = 0; p < display.width() * display.height(); p++) {
            captured.setRgb(p % display.width(), p / display.width(), rgb[3 * p], rgb[3 * p + 1], rgb[3 * p + 2]);
        }
        ImageIo.writePng(captured.toDisplayImage(), out.resolve("captured.png"));
        return window[0].driver();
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
