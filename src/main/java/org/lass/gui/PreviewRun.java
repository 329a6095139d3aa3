package org.lass.gui;

import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;

import org.lass.image.ImageBuffer;
import org.lass.render.Io;
import org.lass.render.RenderJob;
import org.lass.render.RenderResult;
import org.lass.render.Rendered;
import org.lass.sampling.RenderSession;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderStats;
import org.lass.scene.SunflowLog;
import org.sunflow.system.UI;

/**
 * One preview render: a request's {@link RenderJob} run by {@code RenderJob.render} with a
 * {@link PreviewModel} as its live view (lass render's pixels), the console keeping Sunflow's log;
 * its end, failure and cost go to the model, its result and inspectable render to the
 * {@link PreviewResults}. Runs on {@link PreviewRenderer}'s job thread; {@link #cancel()} from any thread.
 */
final class PreviewRun {
    private final PreviewRequest request;
    private final PreviewModel target;
    private final PreviewResults results;
    private final Consumer<String> log;
    private final BooleanSupplier cancelled;
    private volatile RenderSession session;
    private volatile boolean progressive;

    /**
     * @param log where lass's own messages go
     * @param cancelled whether the job this render belongs to was cancelled (checked once the render opened)
     */
    PreviewRun(PreviewRequest request, PreviewModel target, PreviewResults results, Consumer<String> log,
            BooleanSupplier cancelled) {
        this.request = request;
        this.target = target;
        this.results = results;
        this.log = log;
        this.cancelled = cancelled;
    }

    /** Asks the render to stop after its current buckets (Sunflow's ipr: its task); returns at once. */
    void cancel() {
        RenderSession s = session;
        if (s != null) {
            s.cancel();
        }
        if (progressive) {
            UI.taskCancel();
        }
    }

    /** Renders the request into the model; failures end up in the model and the log, not thrown. */
    void run() {
        target.renderStarted();
        target.setTitle(request.sceneName() + " - " + request.policy().describe());
        target.setNote(request.policy().note());
        PreviewChoice choice = request.policy();
        target.setProgressive(choice.isIpr());
        results.forget(target);
        LearnPreview[] learn = new LearnPreview[1];
        SessionDisplay[] display = new SessionDisplay[1];
        // The window's console owns Sunflow's log: the job renders at the verbosity chosen there.
        SunflowLog sunflowLog = SunflowLog.install();
        int verbosity = sunflowLog.verbosity();
        try {
            Io io = new Io(new PrintStream(OutputStream.nullOutputStream()), sunflowLog.stream());
            RenderJob.Viewer viewer = new RenderJob.Viewer() {
                @Override
                public RenderJob.View open(LoadedScene scene, RenderSession s, ImageBuffer reference, String name) {
                    session = s;
                    progressive = s == null;
                    learn[0] = LearnPreview.watch(s, target);
                    display[0] = new SessionDisplay(target, s);
                    if (cancelled.getAsBoolean()) {
                        cancel();
                    }
                    log.accept("rendering " + request.sceneName() + " with " + choice.describe());
                    return new PreviewView(display[0]);
                }

                @Override
                public boolean ownsTheLog() {
                    return true;
                }
            };
            Ran ran;
            if (request.source() != null) {
                ran = request.source().withFile(file -> renderJob(file, verbosity, io, viewer));
            } else {
                ran = renderJob(request.scene(), verbosity, io, viewer);
            }
            progressive = false;
            Rendered rendered = ran.rendered();
            if (rendered == null) {
                target.renderFinished(null);
                return;
            }
            display[0].bindFinal();
            RenderResult result = rendered.render();
            RenderSession s = rendered.session();
            target.renderFinished(new PreviewModel.Cost(result.lass() != null ? result.lass().gridSamplesPerPixel()
                    : result.samples().primarySamplesPerPixel(), result.samples().totalRays(),
                    s == null ? null : s.counters()));
            RenderResult.Learning learning = result.lass() == null ? null : result.lass().learning();
            if (learning != null) {
                target.setPhase(LearnPreview.summary(learning));
            }
            results.putResult(target, result);
            if (s != null && target.state() == PreviewModel.RenderState.DONE
                    && (learn[0] == null || !learn[0].renderedInWaves())) {
                results.putInspectable(target, InspectableRender.of(rendered, ran.job(), choice, learn[0]));
            }
            log.accept(target.statusText());
        } catch (IOException | RuntimeException | LinkageError e) {
            String reason = PreviewRenderer.oneLine(e);
            target.renderFailed(reason);
            log.accept("error: " + reason);
        } finally {
            progressive = false;
            session = null;
        }
    }

    private Ran renderJob(Path file, int verbosity, Io io, RenderJob.Viewer viewer) {
        RenderJob job = request.job(file);
        job = job.withImage(job.image().withVerbosity(verbosity));
        List<Rendered> frames = job.render(io, viewer, r -> { }, true);
        return new Ran(job, frames.isEmpty() ? null : frames.get(0));
    }

    /** A job and its frame (null when it rendered none: cancelled before it began). */
    private record Ran(RenderJob job, Rendered rendered) {
    }

    /** Where the job's pixels go: the window's model; the job's end is read from its result. */
    private record PreviewView(SessionDisplay display) implements RenderJob.View {
        @Override
        public void renderFailed(String message) {
            // the job's exception says it, and the render thread shows it
        }

        @Override
        public void renderFinished(RenderStats stats) {
            // the result's figures are shown once the job returned
        }

        @Override
        public void awaitClosed() {
            // the window stays open whatever the render
        }

        @Override
        public boolean waitsForClose() {
            return false;
        }
    }
}
