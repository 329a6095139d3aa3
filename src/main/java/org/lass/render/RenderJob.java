package org.lass.render;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;
import java.util.function.Consumer;

import org.lass.image.ImageBuffer;
import org.lass.sampling.RenderSession;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderStats;
import org.lass.scene.SceneLoader;
import org.sunflow.core.Display;

/**
 * One render as lass's front ends ask for it, typed: the scene, the image settings, the policy, the
 * label and training settings, and what to write. Every front end (the command line, the demo,
 * the studies, the bench, Spark's driver and tasks) builds one of these and calls {@link #run}; defaults are
 * {@code training.RenderDefaults}'s, values are checked once when the job runs ({@link JobValues}, and
 * the records' constructors for what a record alone can tell), with the command line's messages.
 *
 * @param scene the scene file (.sc, .sca, .scb or .java)
 * @param frames the frames of an animated scene, or null for one image of Sunflow's default frame
 */
public record RenderJob(Path scene, Frames frames, ImageSettings image, PolicyChoice policy, LabelSettings labels,
                        TrainingSettings training, Outputs outputs) {
    public RenderJob {
        if (scene == null || image == null || policy == null || labels == null || training == null || outputs == null) {
            throw new IllegalArgumentException("a render job needs a scene, image settings, a policy, labels, training"
                + " settings and outputs (use the DEFAULT and NONE constants)");
        }
    }

    /** {@code scene} with its own settings, Sunflow's own sampler, nothing written. */
    public static RenderJob of(Path scene) {
        return new RenderJob(scene, null, ImageSettings.SCENE, new PolicyChoice.Stock(), LabelSettings.DEFAULT,
            TrainingSettings.DEFAULT, Outputs.NONE);
    }

    /** Frames {@code start} to {@code end} of an animated scene (checked when the job runs). */
    public record Frames(int start, int end) {
        /** Most frames one job renders. */
        public static final int MAX = 100_000;
    }

    public RenderJob withScene(Path file) {
        return new RenderJob(file, frames, image, policy, labels, training, outputs);
    }

    public RenderJob withFrames(Frames f) {
        return new RenderJob(scene, f, image, policy, labels, training, outputs);
    }

    public RenderJob withImage(ImageSettings settings) {
        return new RenderJob(scene, frames, settings, policy, labels, training, outputs);
    }

    public RenderJob withPolicy(PolicyChoice choice) {
        return new RenderJob(scene, frames, image, choice, labels, training, outputs);
    }

    public RenderJob withLabels(LabelSettings settings) {
        return new RenderJob(scene, frames, image, policy, settings, training, outputs);
    }

    public RenderJob withTraining(TrainingSettings settings) {
        return new RenderJob(scene, frames, image, policy, labels, settings, outputs);
    }

    public RenderJob withOutputs(Outputs files) {
        return new RenderJob(scene, frames, image, policy, labels, training, files);
    }

    /** Whether the render uses lass's sampler: a lass policy, or a heatmap (of lass's contrast policy). */
    public boolean usesLassSampler() {
        return policy.usesLassSampler() || outputs.heatmap() != null;
    }

    /** The first frame this job renders. */
    public int firstFrame() {
        return frames == null ? SceneLoader.DEFAULT_FRAME : frames.start();
    }

    /**
     * Renders the job: its summaries (or nothing) are the caller's to print; logs and warnings go to
     * {@code err}. Bad values are a {@link UsageException}.
     *
     * @return the results, one per frame in order (empty with {@code -buildonly})
     */
    public List<RenderResult> run(PrintStream out, PrintStream err) {
        return render(new Io(out, err), null, r -> { }, true).stream().map(Rendered::render).toList();
    }

    /**
     * Renders the job frame by frame: each frame's result goes to {@code done} as it finishes;
     * {@code viewer} (null: none) shows a single-frame render live.
     *
     * @param keep whether to return the frames too (false: only {@code done} sees them, bounded memory)
     */
    public List<Rendered> render(Io io, Viewer viewer, Consumer<Rendered> done, boolean keep) {
        if (policy instanceof PolicyChoice.Prepared prepared) {
            if (viewer != null) {
                throw new UsageException("a prepared session renders without a viewer");
            }
            Rendered frame = PreparedRender.render(this, prepared.session(), io);
            done.accept(frame);
            return keep ? List.of(frame) : List.of();
        }
        return new JobRunner(this, io, viewer).run(done, keep);
    }

    /** One frame rendered of a single-frame job, or null with {@code -buildonly} (or when interrupted). */
    public Rendered renderOne(Io io) {
        List<Rendered> frames = render(io, null, r -> { }, true);
        return frames.isEmpty() ? null : frames.get(0);
    }

    /**
     * Checks the job's values as a run checks them ({@link JobValues}: the command line's rules and
     * messages, files that must exist), without loading the scene.
     *
     * @return this job
     * @throws UsageException for a bad value
     */
    public RenderJob checked() {
        new JobValues(this);
        return this;
    }

    /** The oracle's (and the training labels') rule this job renders with: its labels with their defaults. */
    public org.lass.features.LabelRule labelRule() {
        return new JobValues(this).rule;
    }

    /** A live view of a render (the preview window), opened after the scene is prepared. */
    public interface Viewer {
        /** Opens the view of one render; {@code reference} and its name may be null. */
        View open(LoadedScene scene, RenderSession session, ImageBuffer reference, String referenceName);

        /**
         * Whether the viewer's front end owns Sunflow's log (the preview window's console: its stream,
         * verbosity and no progress bar), so the run leaves it as it is; else the run sets it from the job.
         */
        default boolean ownsTheLog() {
            return false;
        }
    }

    /** One open view: where the pixels go, and the render's end. */
    public interface View {
        Display display();

        void renderFailed(String message);

        void renderFinished(RenderStats stats);

        /** After the result is complete: waits until the user closes the view. */
        void awaitClosed() throws InterruptedException;

        /** Whether {@link #awaitClosed} waits for the user (the run says so on standard error first). */
        default boolean waitsForClose() {
            return true;
        }
    }
}
