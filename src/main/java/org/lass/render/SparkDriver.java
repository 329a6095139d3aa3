package org.lass.render;

import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Path;

import org.lass.learning.LearnBuckets;
import org.lass.model.ModelFile;
import org.lass.sampling.LassSampler;
import org.lass.sampling.RenderSession;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.Renderer;
import org.lass.scene.SceneLoader;
import org.lass.scene.SceneSettings;

/**
 * The driver's plan and learning of a distributed render: checks the scene and prepares lass's
 * session once, as a task will ({@link #plan}); for a learning render keeps that session and learns
 * on it before the buckets' stages ({@link #learn}); its waves are {@link DriverWaves}.
 */
final class SparkDriver {
    private final RenderJob job;
    /** The run that learns before the buckets' stages (kept by {@link #plan} of a learning render), or null. */
    private LassRun run;
    /** The learning run after {@link #finish}, until {@link #store} took the model store's part. */
    private LassRun finished;
    private LoadedScene scene;

    SparkDriver(RenderJob job) {
        this.job = job;
    }

    /**
     * Loads frame {@code frameNumber} of the scene, applies the flags and prepares lass's session,
     * renders nothing; keeps the session when the driver learns ({@code learning}).
     */
    BucketRender.Plan plan(PrintStream err, int frameNumber, boolean learning) {
        LoadedScene loaded = SceneLoader.load(job.scene(), frameNumber);
        loaded.apply(job.image().toRenderOptions().validate());
        String sceneSampler = loaded.settings().sampler();
        if (!sceneSampler.equals("bucket") && !sceneSampler.equals(LassSampler.NAME)) {
            throw new UsageException("scene " + job.scene() + " asks for Sunflow's '" + sceneSampler + "' sampler;"
                + " lass spark renders with lass's bucket sampler (give -sampler bucket to render it that way)");
        }
        LassRun lass = new LassRun(job);
        lass.validate();
        boolean keep = false;
        try {
            RenderOptions options = lass.prepare(loaded, err);
            loaded.apply(options);
            SceneSettings s = loaded.settings();
            String policy = lass.session().policyName();
            if (learning) {
                run = lass; // learns before the buckets' stage
                scene = loaded;
                keep = true;
            }
            return new BucketRender.Plan(s, LearnBuckets.bucketsAlong(s.width(), s.bucketSize()),
                LearnBuckets.bucketsAlong(s.height(), s.bucketSize()), policy);
        } catch (IOException e) {
            throw new UncheckedIOException(e.getMessage(), e);
        } finally {
            if (!keep) {
                lass.abort();
            }
        }
    }

    /**
     * After {@link #plan}: the local render's learning (its patches at full depth, the probe, training
     * and the quality match) with no bucket, and the model written to {@code modelFile} unless the
     * buckets render with the rule. With a model store ({@code --store}) the look-up was the plan's, with
     * the local render's key: a hit learns nothing and its probe's patches check the stored cutoff (or
     * match one) as locally; a hit at a given cutoff traces nothing and writes the stored model.
     */
    BucketRender.Learned learn(Path modelFile, int bucketsX, int bucketsY) {
        ModelFile stored = run.storedModelAtGivenCutoff();
        if (stored != null) {
            save(stored, modelFile);
            return new BucketRender.Learned(run.cutoff(), RenderResult.Outcome.LEARNED,
                stored.info().provenance().classifierText(), 0, 0, 0);
        }
        RenderSession session = run.session();
        session.onlyBuckets(bucketsX, bucketsY, new boolean[bucketsX * bucketsY]);
        long start = System.nanoTime();
        Renderer.render(scene, new CapturingDisplay());
        double seconds = (System.nanoTime() - start) / 1e9;
        int traced = session.fullDepthPhase() == null ? 0 : session.fullDepthPhase().buckets();
        boolean rule = run.rendersWithRule();
        ModelFile model = run.learnedModel();
        if (!rule && model == null) {
            throw new IllegalStateException("the driver's learning ended without a model");
        }
        String classifier = null;
        if (model != null) {
            save(model, modelFile);
            classifier = model.info().provenance().classifierText();
        }
        RenderResult.Outcome outcome = model == null ? RenderResult.Outcome.RULE_BY_PROBE
            : rule ? RenderResult.Outcome.RULE_BY_MATCH : RenderResult.Outcome.LEARNED;
        return new BucketRender.Learned(run.cutoff(), outcome, classifier, run.learnPatches(), traced, seconds);
    }

    private static void save(ModelFile model, Path file) {
        try {
            model.save(file);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write the learned model: " + e.getMessage(), e);
        }
    }

    /** The waves of a render to a quality, steered by the learning's run (after {@link #learn}). */
    DriverWaves waves() {
        return new DriverWaves(run);
    }

    /**
     * Ends the driver's part of a learning render (releases its session); what it learned stays for
     * {@link #store}.
     */
    void finish() {
        if (run != null) {
            run.abort();
            finished = run;
            run = null;
        }
    }

    /**
     * After {@link #finish}, once the frame's image is written: the model store's part, as a local
     * render gives it (a miss's model written to the store now); null without a store or learning.
     */
    RenderResult.Stored store(PrintStream err) {
        LassRun done = finished;
        finished = null;
        return done == null ? null : done.storeOnDriver(scene, err);
    }
}
