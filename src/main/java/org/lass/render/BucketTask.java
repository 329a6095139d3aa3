package org.lass.render;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;

import org.lass.learning.LearnPatches;
import org.lass.learning.QualityTarget;
import org.lass.sampling.LassSampler;
import org.lass.sampling.Policies;
import org.lass.sampling.QualityProbes;
import org.lass.sampling.RenderSession;
import org.lass.sampling.WavePolicy;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderStats;
import org.lass.scene.Renderer;
import org.lass.scene.SceneLoader;
import org.lass.scene.SunflowLog;
import org.sunflow.core.Display;

/**
 * The task side of a distributed render: the job a task renders (the driver's settings, with the
 * task's own copies of the scene and model, per {@link BucketRender.Stage}) and its render of the
 * buckets it was given.
 */
final class BucketTask {
    private final RenderJob job;
    private final BucketRender.Stage stage;
    private final BucketRender.WaveSetting wave;
    private final int frame;
    private final int requestedPatches;
    private final int tracedPatches;

    BucketTask(RenderJob job, BucketRender.Stage stage, BucketRender.WaveSetting wave, int frame, int requestedPatches,
               int tracedPatches) {
        this.job = job;
        this.stage = stage;
        this.wave = wave;
        this.frame = frame;
        this.requestedPatches = requestedPatches;
        this.tracedPatches = tracedPatches;
    }

    /**
     * The job a task of {@code stage} renders, before {@link SparkJobCheck}: for {@link
     * BucketRender.Stage#LEARNED}, {@code modelFile} is the model the driver learned and {@code cutoff}
     * its cutoff (a null model: Sunflow's rule); for {@link BucketRender.Stage#WAVE}, {@code wave} is the
     * wave's policy (and {@code modelFile} the driver's model when it is the model's).
     */
    static RenderJob jobFor(BucketRender.TaskJob task, Path sceneFile, Path modelFile, int threads,
                            BucketRender.Stage stage, double cutoff, BucketRender.WaveSetting wave) {
        if ((stage == BucketRender.Stage.WAVE) != (wave != null)) {
            throw new IllegalArgumentException("a wave's policy exactly for a wave's task: " + stage + ", " + wave);
        }
        PolicyChoice policy = task.policy();
        LabelSettings labels = task.labels();
        TrainingSettings training = task.training();
        if (stage == BucketRender.Stage.LEARNED || stage == BucketRender.Stage.WAVE) {
            Backend backend = policy instanceof PolicyChoice.Learn l ? l.backend()
                : policy instanceof PolicyChoice.Match m ? m.backend() : null;
            training = new TrainingSettings(training.classifier(), training.folds(), training.seed(), training.balance(),
                training.maxInstances(), training.selectJ48(), null, training.features());
            boolean model = stage == BucketRender.Stage.LEARNED ? modelFile != null
                : wave.kind() == WavePolicy.Kind.LEARNED;
            if (model && modelFile == null) {
                throw new IllegalArgumentException("a wave of the model needs the driver's model file");
            }
            if (!model) {
                // The rule's session; a wave's task swaps in its own policy before it renders.
                policy = new PolicyChoice.BuiltIn(Policies.CONTRAST);
                labels = labels.withThreshold(null);
            } else {
                policy = new PolicyChoice.Learned(modelFile, stage == BucketRender.Stage.WAVE ? wave.setting() : cutoff,
                    backend);
            }
        } else if (policy instanceof PolicyChoice.Learned l) {
            policy = l.withModel(modelFile);
        } else if (policy instanceof PolicyChoice.Match m) {
            policy = m.withModel(modelFile);
        }
        return new RenderJob(sceneFile, null, task.image().withThreads(threads), policy, labels, training,
            Outputs.NONE);
    }

    /** Renders the buckets marked in {@code mask} into {@code display}. Several calls may run at once in one JVM. */
    BucketRender.RenderedBuckets render(int bucketsX, int bucketsY, boolean[] mask, Display display) {
        SunflowLog.install();
        LassSampler.register();
        LassRun lass = new LassRun(job);
        lass.validate();
        try {
            LoadedScene scene = SceneLoader.load(job.scene(), frame);
            scene.apply(job.image().toRenderOptions().validate());
            scene.apply(lass.prepare(scene, System.err));
            RenderSession session = lass.session();
            session.onlyBuckets(bucketsX, bucketsY, mask);
            if (stage != BucketRender.Stage.RENDER && tracedPatches > 0) {
                session.reusePatches(s -> LearnPatches.traced(s, requestedPatches, tracedPatches));
            }
            if (stage == BucketRender.Stage.WAVE) {
                if (wave.kind() != WavePolicy.Kind.LEARNED) {
                    session.renderWith(wave.kind() == WavePolicy.Kind.RULE ? WavePolicy.rule(wave.setting())
                        : WavePolicy.full());
                }
                session.probing(QualityProbes.forImage(lass.grid()));
            }
            RenderStats stats = Renderer.render(scene, display);
            return new BucketRender.RenderedBuckets(stats, session.counters(),
                stage == BucketRender.Stage.WAVE ? session.probes().buckets() : null);
        } catch (IOException e) {
            throw new UncheckedIOException(e.getMessage(), e);
        } finally {
            lass.abort();
        }
    }
}
