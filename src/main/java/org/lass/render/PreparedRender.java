package org.lass.render;

import org.lass.features.LabelRule;
import org.lass.sampling.LassSampler;
import org.lass.sampling.RenderSession;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.RenderStats;
import org.lass.scene.Renderer;
import org.lass.scene.SceneLoader;
import org.lass.scene.SunflowLog;

/**
 * Renders a job whose policy is a session the caller prepared ({@link PolicyChoice.Prepared}): the
 * scene with the job's image settings, lass's sampler with that session, and the result described
 * as {@link LassRun} describes a built-in policy's ({@link FrameResult}). One frame (the scene's default
 * or the job's one frame, {@code Frames(f, f)}), nothing written;
 * or a frame rendered before, again with another session ({@link Rendered#renderAgain}).
 */
final class PreparedRender {
    private PreparedRender() {
    }

    /** The one frame of {@code job}, rendered with {@code session}. */
    static Rendered render(RenderJob job, RenderSession session, Io io) {
        refuseWhatItCannotDo(job);
        ImageSettings image = job.image();
        SunflowLog.install().verbosity(image.verbosity()).stream(io.err())
            .progress(image.progress() || System.console() != null);
        LabelRule rule = job.labelRule();
        RenderOptions options = image.toRenderOptions().validate();
        LoadedScene scene = SceneLoader.load(job.scene(), job.firstFrame());
        scene.apply(options);
        return render(scene, session, rule);
    }

    /**
     * {@code frame}'s scene rendered again, as it is set up, with {@code session} (an oracle session
     * described with the default labels): the replay of some buckets of a render that happened.
     */
    static Rendered again(Rendered frame, RenderSession session) {
        return render(frame.scene(), session, RenderJob.of(frame.scene().file()).labelRule());
    }

    private static Rendered render(LoadedScene scene, RenderSession session, LabelRule rule) {
        LassSampler.register();
        session.register();
        try {
            scene.apply(new RenderOptions().sampler(LassSampler.NAME).parameter(RenderSession.OPTION, session.id()));
            CapturingDisplay display = new CapturingDisplay();
            RenderStats stats = Renderer.render(scene, display);
            boolean inexactOracle = session.policyName().equals("oracle") && scene.usesOrderDependentCache();
            RenderResult.Session described = FrameResult.session(session, null, null, Double.NaN, rule.kind(),
                rule.threshold(), rule, inexactOracle);
            RenderResult result = FrameResult.of(scene, stats, described, null, RenderResult.Files.NONE);
            return new Rendered(scene, display, stats, session, result, null);
        } finally {
            session.unregister();
        }
    }

    private static void refuseWhatItCannotDo(RenderJob job) {
        // One frame: the scene's default, or the one frame of an animated scene the job names
        // (-anim F F), e.g. the demo's full-depth pass of each frame.
        if (job.frames() != null && job.frames().start() != job.frames().end()) {
            throw new UsageException("a prepared session renders one frame, not -anim " + job.frames().start() + " "
                + job.frames().end());
        }
        if (!job.outputs().equals(Outputs.NONE)) {
            throw new UsageException("a prepared session writes nothing: read the image from the result");
        }
        ImageSettings image = job.image();
        if (image.buildOnly()) {
            throw new UsageException("a prepared session renders: leave -buildonly out");
        }
        if (image.sampler() != null && !image.sampler().equals(LassSampler.NAME)) {
            throw new UsageException("a prepared session renders with lass's sampler, not -sampler " + image.sampler());
        }
    }
}
