package org.lass.cli;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.function.Consumer;

import org.lass.gui.PreviewWindow;
import org.lass.io.StopNotice;
import org.lass.metrics.ErrorReport;
import org.lass.render.RenderResult;
import org.lass.render.ResultJson;
import org.lass.render.SummaryText;
import org.lass.sampling.LassSampler;
import org.lass.sampling.RenderSession;
import org.lass.scene.TeeDisplay;
import org.sunflow.core.Display;

import org.lass.scene.CapturingDisplay;
import org.lass.scene.ImageFile;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.RenderStats;
import org.lass.scene.RenderSummary;
import org.lass.scene.Renderer;
import org.lass.scene.SceneLoader;
import org.lass.scene.SunflowLog;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code lass render SCENE [flags]}: renders a scene as Sunflow's command line would and prints
 * a summary (resolution, sampler, samples per pixel, rays, wall time) to standard output.
 */
@Command(name = "render", mixinStandardHelpOptions = true, separator = " ", sortOptions = false,
        description = "Render a Sunflow scene and print a summary of what it cost.")
public final class RenderCommand implements Callable<Integer> {
    @Mixin
    RenderFlags flags = new RenderFlags();

    @Mixin
    LassFlags lassFlags = new LassFlags();

    private final Io io;

    public RenderCommand(Io io) {
        this.io = io;
    }

    @Option(names = "--json", description = "Print the result as JSON instead of the text summary: one object on one"
            + " line per frame, on standard output.")
    boolean json;

    /** Sees every result {@link #call} prints (null: none), for in-process callers of the command line. */
    private Consumer<RenderResult> printed;

    /**
     * What a render produced: the scene, its pixels, its cost, lass's session (null for Sunflow's own
     * sampler) and the typed result its summary is printed from.
     */
    public record Result(LoadedScene scene, CapturingDisplay image, RenderStats stats, RenderSession session,
                         RenderResult render) {
        /** The error against {@code --reference}, or null without one. */
        public ErrorReport error() {
            return render.reference() == null ? null : render.reference().error();
        }

        /** The summary lines, formatted from {@link #render}. */
        public RenderSummary summary() {
            return SummaryText.of(render);
        }

        Result withRender(RenderResult r) {
            return new Result(scene, image, stats, session, r);
        }
    }

    /** Hands every result {@link #call} prints to {@code consumer} too. */
    RenderCommand onPrinted(Consumer<RenderResult> consumer) {
        this.printed = consumer;
        return this;
    }

    @Override
    public Integer call() {
        if (flags.anim != null) {
            executeAnimation(this::print, false);
            return 0;
        }
        Result result = execute();
        if (result != null) {
            print(result);
        }
        return 0;
    }

    /** The text summary, or with {@code --json} the same result as one line of JSON. */
    private void print(Result result) {
        io.out().print(json ? ResultJson.write(result.render()) + System.lineSeparator() : result.summary().format());
        if (printed != null) {
            printed.accept(result.render());
        }
    }

    /** Renders as the flags say (one frame; see {@link #executeAnimation} for {@code -anim}); null with {@code -buildonly}. */
    public Result execute() {
        if (flags.anim != null) {
            throw new UsageException("-anim renders several frames: use executeAnimation");
        }
        setUp();
        LassRun lass = new LassRun(lassFlags);
        lass.validate(flags);
        try (StopNotice notice = StopNotice.install(io.err(), "render stopped"
                + (flags.output == null ? "" : "; " + flags.output + " not written"))) {
            return renderFrame(SceneLoader.DEFAULT_FRAME, flags.output, lass);
        }
    }

    /**
     * {@code -anim START END}: loads and renders each frame in turn, as Sunflow does, writing
     * {@code -o}'s pattern with the frame number. With {@code --learn} the first frame learns and
     * the others render with its model. Every result goes to {@code done} as its frame finishes.
     *
     * @return the frames' results in order (empty with {@code -buildonly})
     */
    public List<Result> executeAnimation(Consumer<Result> done) {
        return executeAnimation(done, true);
    }

    /** As {@link #executeAnimation(Consumer)}; without {@code keepResults} only {@code done} sees each frame (bounded memory). */
    private List<Result> executeAnimation(Consumer<Result> done, boolean keepResults) {
        int start = flags.anim[0];
        int end = flags.anim[1];
        if (start > end) {
            throw new UsageException("-anim " + start + " " + end + ": the first frame comes after the last");
        }
        if ((long) end - start >= MAX_FRAMES) {
            throw new UsageException("-anim " + start + " " + end + ": at most " + MAX_FRAMES + " frames per run");
        }
        if (start < 0) {
            throw new UsageException("-anim " + start + " " + end + ": frame numbers start at 0");
        }
        if (flags.output != null && start < end && !flags.output.getFileName().toString().contains("#")) {
            throw new UsageException("-anim writes one image per frame: put a # for the frame number in -o's file name,"
                + " e.g. -o " + withFrameMark(flags.output));
        }
        if (lassFlags.preview) {
            throw new UsageException("--preview shows one render: leave it out with -anim");
        }
        setUp();
        // A reference with a # is one image per frame, numbered as -o's.
        Path referencePattern = lassFlags.reference;
        boolean perFrame = referencePattern != null && referencePattern.getFileName().toString().contains("#");
        if (perFrame) {
            lassFlags.reference = framePath(referencePattern, start);
        }
        LassRun first = new LassRun(lassFlags).servingFrames(end - start + 1);
        first.validate(flags);
        List<Result> results = new ArrayList<>();
        try (StopNotice notice = StopNotice.install(io.err(), "")) {
            for (int frame = start; frame <= end; frame++) {
                notice.set(stoppedAt(frame, start, end));
                if (perFrame) {
                    lassFlags.reference = framePath(referencePattern, frame);
                }
                LassRun lass = frame == start ? first : LassRun.reusing(lassFlags, first, start);
                if (frame > start) {
                    lass.validate(flags);
                }
                Result result = renderFrame(frame, flags.output == null ? null : framePath(flags.output, frame), lass);
                if (result == null) {
                    return results;
                }
                result = result.withRender(result.render().withFrame(new RenderResult.Frame(frame, start, end)));
                if (frame == start) {
                    if (start < end && !result.scene().animated()) {
                        io.err().println("warning: " + flags.scene + " does not read currentFrame(): every frame is the"
                            + " same image");
                    }
                }
                if (keepResults) {
                    results.add(result);
                }
                done.accept(result);
            }
        }
        return results;
    }

    /** The line a Ctrl-C during {@code frame} prints: the frame stopped and the frames that are complete. */
    private String stoppedAt(int frame, int start, int end) {
        String written = flags.output == null ? "" : " (" + framePath(flags.output, frame) + " not written)";
        String complete = frame == start ? "no frame is complete"
            : frame == start + 1 ? "frame " + start + " is complete" : "frames " + start + ".." + (frame - 1) + " are complete";
        return "frame " + frame + " of " + start + ".." + end + " stopped" + written + "; " + complete;
    }

    /** Most frames one {@code -anim} run renders. */
    static final int MAX_FRAMES = 100_000;

    /** {@code -o}'s file for a frame: the first {@code #} in the file name becomes the number, zero-padded to 4 digits. */
    static Path framePath(Path pattern, int frame) {
        String name = pattern.getFileName().toString();
        int at = name.indexOf('#');
        if (at < 0) {
            return pattern;
        }
        String file = name.substring(0, at) + String.format(Locale.ROOT, "%04d", frame) + name.substring(at + 1);
        Path parent = pattern.getParent();
        return parent == null ? Path.of(file) : parent.resolve(file);
    }

    private static String withFrameMark(Path output) {
        String name = output.getFileName().toString();
        int dot = name.lastIndexOf('.');
        return output.resolveSibling(dot < 0 ? name + ".#" : name.substring(0, dot) + ".#" + name.substring(dot)).toString();
    }

    private void setUp() {
        SunflowLog.install().verbosity(flags.verbosity).stream(io.err())
                .progress(flags.progress || System.console() != null);
        LassSampler.register();
    }

    private Result renderFrame(int frame, Path outputPath, LassRun lass) {
        RenderOptions options = flags.toRenderOptions().validate();
        ImageFile output = outputPath == null || flags.buildOnly ? null : ImageFile.create(outputPath);
        boolean done = false;
        try {
            LoadedScene scene = SceneLoader.load(flags.scene, frame);
            scene.apply(options);
            if (flags.buildOnly) {
                io.out().println("built " + scene.file() + " (sha256 " + scene.contentHash() + ")");
                done = true;
                return null;
            }
            org.lass.scene.RenderBudget budget = org.lass.scene.RenderBudget.of(scene, lass.active(),
                output == null ? null : output.target());
            lass.addTo(budget);
            budget.check();
            RenderOptions lassOptions = lass.prepare(scene, io.err());
            if (lassOptions != null) {
                scene.apply(lassOptions);
            }
            PreviewWindow window = null;
            if (lassFlags.preview) {
                PreviewWindow.requireDisplay();
                window = PreviewWindow.attach(scene.file().getFileName().toString(), lass.session(),
                    lass.referenceImage(), lassFlags.reference == null ? null : lassFlags.reference.toString());
            }
            Display forward = output == null ? null : output.display();
            if (window != null) {
                forward = forward == null ? window.display() : new TeeDisplay(forward, window.display());
            }
            CapturingDisplay display = new CapturingDisplay(forward);
            RenderStats stats;
            try {
                stats = Renderer.render(scene, display);
            } catch (RuntimeException e) {
                if (window != null) {
                    window.renderFailed(Main.oneLine(e.getMessage()));
                }
                throw e;
            }
            if (window != null) {
                window.renderFinished(stats);
            }
            RenderResult result = lass.finish(scene, display, stats, io.err());
            if (output != null) {
                output.commit();
                result = result.withImage(output.target().toString());
            }
            done = true;
            if (window != null) {
                io.err().println("close the preview window to finish");
                window.awaitClosed();
            }
            return new Result(scene, display, stats, lass.session(), result);
        } catch (IOException e) {
            throw new UncheckedIOException(e.getMessage(), e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return null;
        } finally {
            if (!done) {
                lass.abort();
            }
            if (output != null) {
                output.close();
            }
        }
    }
}
