package org.lass.gui;

import java.util.Locale;

import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.lass.model.ModelFile;
import org.lass.model.ModelInfo;
import org.lass.model.ModelTarget;
import org.lass.model.RefineClassifier;
import org.lass.sampling.FullPolicy;
import org.lass.sampling.LearnPatches;
import org.lass.sampling.LearnPlan;
import org.lass.sampling.PhaseStats;
import org.lass.sampling.Policies;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.QualityMatch;
import org.lass.sampling.RenderSession;
import org.lass.sampling.SamplerSettings;
import org.lass.scene.LoadedScene;
import org.lass.scene.SceneSettings;
import org.lass.training.Balance;
import org.lass.training.RenderDefaults;
import org.lass.training.InRenderLearning;
import org.lass.training.Trainer;

/**
 * {@code preview --learn}: the phases of {@code render --learn} in the window. Small patches
 * spread over the image at full depth, a fixed-parameter model trained in memory, then every
 * bucket with it, in one render call, with the command line's defaults (below), so the image
 * has the same bytes as {@code render SCENE --learn} ({@code PreviewLearnTest} checks it),
 * including its quality match of the cutoff. The model's status line follows the phases.
 */
final class LearnPreview {
    /** {@code render --learn}'s defaults. */
    static final double SHARE = LearnPatches.DEFAULT_SHARE;
    static final double THRESHOLD = RenderDefaults.LEARN_THRESHOLD;
    static final double CUTOFF = RenderDefaults.LEARN_CUTOFF;
    static final int MAX_INSTANCES = RenderDefaults.LEARN_MAX_INSTANCES;
    static final String CLASSIFIER = RenderDefaults.LEARN_CLASSIFIER;
    static final long SEED = RenderDefaults.SEED;
    static final Balance BALANCE = RenderDefaults.BALANCE;
    static final FeatureSet FEATURES = RenderDefaults.FEATURES;

    private final PreviewModel model;
    private final SceneSettings settings;
    private final int patches;
    private final RenderSession session;
    private final LabelRule rule = new LabelRule(LabelKind.MEAN, THRESHOLD, LabelRule.DEFAULT_LEVEL_SCALE);
    private final InRenderLearning learning;
    private volatile PolicyFactory learnedFactory;
    private int patchesSeen;

    /**
     * Sets up the learning session for {@code scene} (overrides already applied).
     *
     * @throws IllegalArgumentException when there is nothing to learn, in
     *     the command line's words
     */
    LearnPreview(LoadedScene scene, PreviewModel model) {
        this.model = model;
        this.settings = scene.settings();
        if (settings.aaMax() <= 0 || settings.aaMax() <= settings.aaMin()) {
            throw new IllegalArgumentException("nothing to learn at -aa " + settings.aaMin() + " " + settings.aaMax()
                    + ": --learn needs a finest depth D >= 1 above the coarsest, e.g. -aa 0 2");
        }
        patches = LearnPatches.defaultCount(settings.width(), settings.height());
        ModelInfo info = ModelInfo.builder().featureSet(FEATURES).labelKind(rule.kind())
                .aaDepths(settings.aaMin(), settings.aaMax()).threshold(THRESHOLD).levelScale(rule.levelScale())
                .target(ModelTarget.CLASS).trainingScene(scene.file().toString(), scene.contentHash())
                .cutoff(CUTOFF).build();
        // As render --learn without --cutoff: the cutoff is matched on the held-out patches to
        // the error Sunflow's contrast rule gives there.
        learning = new InRenderLearning(new InRenderLearning.Plan(info, rule, CLASSIFIER, BALANCE, MAX_INSTANCES, SEED,
                true, null, CUTOFF, patches,
                settings.threads() > 0 ? settings.threads() : Runtime.getRuntime().availableProcessors()), model::setPhase);
        LearnPlan plan = new LearnPlan(patches, rule, true, 1, true, (sequence, geometry, grid) -> {
            learning.observer().bucketDone(sequence, geometry, grid);
            fullBucketDone();
        }, grid -> {
            PolicyFactory factory = learning.learn(grid);
            learnedFactory = factory;
            model.setPhase("phase 2: the buckets with the learned model (cutoff " + learning.cutoff() + ")");
            return factory;
        });
        session = new RenderSession("learned in the render", s -> new FullPolicy()).learnFirst(plan);
        model.setPhase("phase 1: full-depth patches 0/" + patches);
    }

    /** The cutoff the adaptive buckets used (the matched one), or {@link #CUTOFF} before training. */
    double cutoff() {
        return learning.cutoff();
    }

    private void fullBucketDone() {
        int seen;
        synchronized (this) {
            seen = ++patchesSeen;
        }
        model.setPhase("phase 1: full-depth patches " + seen + "/" + patches);
    }

    /** The session to register and render with. */
    RenderSession session() {
        return session;
    }

    /** The buckets' policy: the learned one, the rule when the probe found learning would not pay, or null before. */
    PolicyFactory learnedFactory() {
        return learnedFactory != null ? learnedFactory : fellBack() ? Policies.factory("contrast", rule) : null;
    }

    /** Whether the probe found that learning would not pay for itself, so the rule renders. */
    boolean fellBack() {
        return session.budget() != null && session.budget().fallsBack();
    }

    /** The trained model (for the inspector and Save model), or null before training ended. */
    ModelFile trainedModel() {
        return learning.model();
    }

    RefineClassifier backend() {
        return learning.backend();
    }

    /** One line for the status: the phases' buckets, times and samples per pixel. */
    String summary() {
        SamplerSettings s = session.settings();
        PhaseStats full = session.fullDepthPhase();
        PhaseStats adaptive = session.adaptivePhase();
        StringBuilder text = new StringBuilder();
        if (full != null && s != null) {
            text.append(String.format(Locale.ROOT, "full-depth %d patches %.2f s %.3f spp", full.buckets(),
                    full.seconds(), full.samplesPerPixel(s)));
        }
        Trainer.FixedTraining training = learning.training();
        QualityMatch.Match quality = learning.quality();
        if (training != null) {
            text.append(String.format(Locale.ROOT, ", training %.2f s (%s)", session.learnNanos() / 1e9,
                    training.constant() ? training.warnings().get(0) : "REPTree, "
                            + (training.data().totalNo() + training.data().totalYes()) + " nodes"));
        }
        if (quality != null) {
            text.append(String.format(Locale.ROOT, ", cutoff %s matched to contrast's error (%s)", learning.cutoff(),
                    quality.reached() ? "reached" : "not reached"));
        }
        if (fellBack()) {
            text.append(", learning would not pay for itself: Sunflow's rule renders");
        }
        if (adaptive != null && s != null) {
            text.append(String.format(Locale.ROOT, ", buckets %d %.2f s %.3f spp", adaptive.buckets(),
                    adaptive.seconds(), adaptive.samplesPerPixel(s)));
        }
        return text.toString();
    }
}
