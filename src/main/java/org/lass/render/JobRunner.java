package org.lass.render;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Consumer;

import org.lass.io.StopNotice;
import org.lass.sampling.LassSampler;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.ImageFile;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderBudget;
import org.lass.scene.RenderOptions;
import org.lass.scene.RenderStats;
import org.lass.scene.Renderer;
import org.lass.scene.SceneLoader;
import org.lass.scene.SunflowLog;
import org.lass.scene.TeeDisplay;
import org.sunflow.core.Display;

/**
 * Runs a {@link RenderJob}: one frame, or {@code -anim}'s frames in turn (with {@code --learn} or
 * {@code --quality} the first frame learns and the others render with what it learned, tracing no
 * full-depth patches of their own unless the frame before was misjudged: {@link LassRun#reusing}),
 * each through {@link LassRun}.
 */
final class JobRunner {
    private final RenderJob job;
    private final Io io;
    private final RenderJob.Viewer viewer;

    JobRunner(RenderJob job, Io io, RenderJob.Viewer viewer) {
        this.job = job;
        this.io = io;
        this.viewer = viewer;
    }

    List<Rendered> run(Consumer<Rendered> done, boolean keep) {
        if (job.frames() != null) {
            return animation(done, keep);
        }
        setUp();
        LassRun lass = new LassRun(job);
        lass.validate();
        Path output = job.outputs().image();
        List<Rendered> results = new ArrayList<>();
        try (StopNotice notice = StopNotice.install(io.err(), "render stopped"
                + (output == null ? "" : "; " + output + " not written"))) {
            Rendered result = renderFrame(SceneLoader.DEFAULT_FRAME, output, lass);
            if (result != null) {
                results.add(result);
                done.accept(result);
            }
        }
        return results;
    }

    /** {@code -anim START END}: loads and renders each frame in turn, writing the image pattern with the frame number. */
    private List<Rendered> animation(Consumer<Rendered> done, boolean keepResults) {
        int start = job.frames().start();
        int end = job.frames().end();
        Path output = job.outputs().image();
        if (start > end) {
            throw new UsageException("-anim " + start + " " + end + ": the first frame comes after the last");
        }
        if ((long) end - start >= RenderJob.Frames.MAX) {
            throw new UsageException("-anim " + start + " " + end + ": at most " + RenderJob.Frames.MAX + " frames per run");
        }
        if (start < 0) {
            throw new UsageException("-anim " + start + " " + end + ": frame numbers start at 0");
        }
        if (output != null && start < end && !output.getFileName().toString().contains("#")) {
            throw new UsageException("-anim writes one image per frame: put a # for the frame number in -o's file name,"
                + " e.g. -o " + withFrameMark(output));
        }
        if (viewer != null) {
            throw new UsageException("--preview shows one render: leave it out with -anim");
        }
        setUp();
        // A reference with a # is one image per frame, numbered as the image's.
        Path referencePattern = job.outputs().reference();
        boolean perFrame = referencePattern != null && referencePattern.getFileName().toString().contains("#");
        LassRun first = new LassRun(frameJob(referencePattern, perFrame, start)).servingFrames(end - start + 1)
            .atFrame(start);
        first.validate();
        List<Rendered> results = new ArrayList<>();
        LassRun previous = first;
        try (StopNotice notice = StopNotice.install(io.err(), "")) {
            for (int frame = start; frame <= end; frame++) {
                notice.set(stoppedAt(frame, start, end));
                LassRun lass = frame == start ? first
                    : LassRun.reusing(frameJob(referencePattern, perFrame, frame), previous, frame);
                previous = lass;
                if (frame > start) {
                    lass.validate();
                }
                Rendered result = renderFrame(frame, output == null ? null : framePath(output, frame), lass);
                if (result == null) {
                    return results;
                }
                result = result.withRender(result.render().withFrame(new RenderResult.Frame(frame, start, end)));
                if (frame == start && start < end && !result.scene().animated()) {
                    io.err().println("warning: " + job.scene() + " does not read currentFrame(): every frame is the"
                        + " same image");
                }
                if (keepResults) {
                    results.add(result);
                }
                done.accept(result);
            }
        }
        return results;
    }

    private RenderJob frameJob(Path referencePattern, boolean perFrame, int frame) {
        return perFrame ? job.withOutputs(job.outputs().withReference(framePath(referencePattern, frame))) : job;
    }

    /** The line a Ctrl-C during {@code frame} prints: the frame stopped and the frames that are complete. */
    private String stoppedAt(int frame, int start, int end) {
        Path output = job.outputs().image();
        String written = output == null ? "" : " (" + framePath(output, frame) + " not written)";
        String complete = frame == start ? "no frame is complete"
            : frame == start + 1 ? "frame " + start + " is complete" : "frames " + start + ".." + (frame - 1) + " are complete";
        return "frame " + frame + " of " + start + ".." + end + " stopped" + written + "; " + complete;
    }

    /** The image file of a frame: the first {@code #} in the file name becomes the number, zero-padded to 4 digits. */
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
        if (viewer == null || !viewer.ownsTheLog()) {
            SunflowLog.install().verbosity(job.image().verbosity()).stream(io.err())
                .progress(job.image().progress() || System.console() != null);
        }
        LassSampler.register();
    }

    private Rendered renderFrame(int frame, Path outputPath, LassRun lass) {
        RenderOptions options = job.image().toRenderOptions().validate();
        boolean buildOnly = job.image().buildOnly();
        ImageFile output = outputPath == null || buildOnly ? null : ImageFile.create(outputPath);
        boolean done = false;
        try {
            LoadedScene scene = SceneLoader.load(job.scene(), frame);
            scene.apply(options);
            if (buildOnly) {
                io.out().println("built " + scene.file() + " (sha256 " + scene.contentHash() + ")");
                done = true;
                return null;
            }
            RenderBudget budget = RenderBudget.of(scene, lass.active(), output == null ? null : output.target());
            lass.addTo(budget);
            budget.check();
            RenderOptions lassOptions = lass.prepare(scene, io.err());
            if (lassOptions != null) {
                scene.apply(lassOptions);
            }
            RenderJob.View view = null;
            if (viewer != null) {
                Path reference = job.outputs().reference();
                view = viewer.open(scene, lass.session(), lass.referenceImage(),
                    reference == null ? null : reference.toString());
            }
            Display forward = output == null ? null : output.display();
            if (view != null) {
                forward = forward == null ? view.display() : new TeeDisplay(forward, view.display());
            }
            CapturingDisplay display = new CapturingDisplay(forward);
            RenderStats stats;
            try {
                stats = Renderer.render(scene, display);
            } catch (RuntimeException e) {
                if (view != null) {
                    String message = e.getMessage() == null ? "" : e.getMessage();
                    view.renderFailed(message.replaceAll("\\s*[\\r\\n]+\\s*", " ").trim());
                }
                throw e;
            }
            if (view != null) {
                view.renderFinished(stats);
            }
            RenderResult result = lass.finish(scene, display, stats, io.err());
            if (output != null) {
                output.commit();
                result = result.withImage(output.target().toString());
            }
            done = true;
            if (view != null && view.waitsForClose()) {
                io.err().println("close the preview window to finish");
                view.awaitClosed();
            }
            return new Rendered(scene, display, stats, lass.session(), result, lass.learnedModel());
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
