package org.lass.render;

import org.lass.features.LabelRule;
import org.lass.learning.InRenderLearning;
import org.lass.learning.LearnBudget;
import org.lass.learning.LearnPatches;
import org.lass.learning.LearningOutcome;
import org.lass.learning.LearnPlan;
import org.lass.learning.Learner;
import org.lass.learning.QualityMatch;
import org.lass.learning.WaveControl;
import org.lass.model.ModelFile;
import org.lass.model.ModelInfo;
import org.lass.model.RefineClassifier;
import org.lass.sampling.FullPolicy;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.QualityProbes;
import org.lass.sampling.RenderSession;
import org.lass.sampling.SamplerSettings;
import org.lass.scene.SceneSettings;
import org.lass.training.Trainer;
import org.lass.training.TrainerOptions;

/**
 * The learning plan of one frame: {@code --learn} (full-depth patches, fixed-parameter training
 * between the phases) or {@code --match} (a model's cutoff matched on the patches, no training).
 * It chooses the patches, builds the session that renders them first, and keeps what the learning
 * produced for the frame's {@link LassRun} and its {@link FrameResult}.
 */
final class FrameLearning {
    private final InRenderLearning learning;
    private final int patches;
    /** {@code --match}: the first phase only sets the cutoff. */
    private final boolean matchOnly;
    private final LabelRule rule;
    private final int framesServed;
    private final JobValues v;
    /** Told once the learning has run, after this has taken its results. */
    private final Runnable onLearned;
    private Trainer.FixedTraining learned;
    private ModelFile model;
    private RefineClassifier backend;
    private double cutoff;
    private QualityMatch.Match quality;
    private boolean ruleFallback;

    private FrameLearning(InRenderLearning learning, int patches, boolean matchOnly, LabelRule rule, int framesServed,
                          JobValues v, Runnable onLearned) {
        this.learning = learning;
        this.patches = patches;
        this.matchOnly = matchOnly;
        this.rule = rule;
        this.framesServed = framesServed;
        this.v = v;
        this.onLearned = onLearned;
    }

    /**
     * The full-depth patches of {@code --learn} or {@code --match}: the share given, or the default
     * count; usage errors for a grid without depth to refine.
     */
    static int patches(String flag, JobValues v, SamplerSettings grid, SceneSettings settings) {
        if (grid.maxDepth <= 0 || grid.maxDepth <= grid.minDepth) {
            throw new UsageException("nothing to learn at -aa " + grid.minDepth + " " + grid.maxDepth + ": " + flag
                + " needs a finest depth D >= 1 above the coarsest, e.g. -aa 0 2");
        }
        return v.givenShare == null ? LearnPatches.defaultCount(settings.width(), settings.height())
            : LearnPatches.count(settings.width(), settings.height(), v.learnShare);
    }

    /**
     * {@code --learn}: the session renders the lattice's buckets at full depth into an in-memory
     * sample, trains with fixed parameters between the phases, and renders the rest with the model.
     */
    static FrameLearning learn(JobValues v, SceneSettings settings, ModelInfo info, LabelRule rule,
                               TrainerOptions trainerOptions, double cutoff, int patches, int framesServed,
                               Runnable onLearned) {
        InRenderLearning learning = new InRenderLearning(new InRenderLearning.Plan(info, rule,
            trainerOptions.classifier, trainerOptions.balance, trainerOptions.maxInstances, trainerOptions.seed,
            v.backendChoice != Backend.WEKA, v.givenCutoff, cutoff, patches, threads(settings), v.quality),
            phase -> { });
        return new FrameLearning(learning, patches, false, rule, framesServed, v, onLearned);
    }

    /**
     * {@code --adaptive MODEL --match}: a share of the buckets at full depth, the model's cutoff
     * matched on them to Sunflow's contrast rule (no training), the rest with the model.
     */
    static FrameLearning match(JobValues v, SceneSettings settings, ModelFile given, RefineClassifier backend,
                               LabelRule rule, double cutoff, int patches, int framesServed, Runnable onLearned) {
        InRenderLearning learning = new InRenderLearning(new InRenderLearning.Plan(given.info(), rule, null, null, 0,
            0, v.backendChoice != Backend.WEKA, null, cutoff, patches, threads(settings), v.quality), given, backend,
            phase -> { });
        return new FrameLearning(learning, patches, true, rule, framesServed, v, onLearned);
    }

    private static int threads(SceneSettings settings) {
        return settings.threads() > 0 ? settings.threads() : Runtime.getRuntime().availableProcessors();
    }

    /**
     * The session that renders the patches at full depth, learns (or matches) between the phases
     * and renders the rest with what it learned; a render to a PSNR measures its own error while it
     * renders ({@link QualityProbes}).
     */
    RenderSession session(String policyName, SamplerSettings grid) {
        RenderSession s = new RenderSession(policyName, x -> new FullPolicy()).learnFirst(plan(grid));
        return v.quality == null ? s : s.probing(QualityProbes.forImage(grid));
    }

    /**
     * The two phases over {@link #learning}: between them it learns (or matches), and this takes its
     * results. A learning whose probe sets the patches may grow them for its match's aim.
     */
    private LearnPlan plan(SamplerSettings grid) {
        boolean budgeted = v.givenShare == null && v.quality == null;
        int aimedCap = budgeted && !matchOnly ? LearnPatches.aimedCap(grid, patches) : patches;
        return new LearnPlan(patches, rule, !matchOnly, matchOnly ? 1 : framesServed, budgeted, learning.observer(),
            new Learner.Forwarding() {
                @Override
                public Learner delegate() {
                    return learning;
                }

                @Override
                public PolicyFactory learn(SamplerSettings grid) throws Exception {
                    PolicyFactory adaptive = learning.learn(grid);
                    LearningOutcome outcome = learning.outcome();
                    learned = outcome.training();
                    model = outcome.model();
                    backend = outcome.backend();
                    cutoff = outcome.cutoff();
                    quality = outcome.quality();
                    ruleFallback = outcome.ruleFallback();
                    onLearned.run();
                    return adaptive;
                }
            }, aimedCap);
    }

    /**
     * Keeps a render to a quality's held-out patches after the frame, for the later frames of
     * {@code -anim} to predict their error from ({@code learning.FrameCarry}); without a target they
     * render at this frame's cutoff and need none.
     */
    void keepPatchesForLaterFrames() {
        if (v.quality != null) {
            learning.keepPatches();
        }
    }

    /**
     * A match of a model that comes with a cutoff worth trusting (a store hit's that won its match, or
     * the one a model was saved with): the probe's patches check it, and the other patches are traced
     * and the cutoff matched only when they show it misjudges this image ({@code learning.StoredCutoff}).
     * Not with a share the user gave (traced whole) or a quality.
     */
    void confirmStoredCutoff(double stored) {
        if (matchOnly && v.givenShare == null && v.quality == null) {
            learning.confirmStoredCutoff(stored);
        }
    }

    /** The learning itself (its timings, match figures, waves and quality choice). */
    InRenderLearning inRender() {
        return learning;
    }

    /** The patches the learning asks for. */
    int patches() {
        return patches;
    }

    /** Whether this only matches a given model's cutoff ({@code --match}, no training). */
    boolean matchOnly() {
        return matchOnly;
    }

    /** The training between the phases, or null (not learned yet, matching only, or stopped at the probe). */
    Trainer.FixedTraining learned() {
        return learned;
    }

    /** The model the learning produced, as it took it, or null before. */
    ModelFile model() {
        return model;
    }

    /** The back end the learned model is queried through, or null before the learning. */
    RefineClassifier backend() {
        return backend;
    }

    /** The cutoff the learning chose (after it ran). */
    double cutoff() {
        return cutoff;
    }

    /** The cutoff matched to a quality, or null. */
    QualityMatch.Match quality() {
        return quality;
    }

    /** Whether the match found the model would not pay (the buckets render with Sunflow's rule). */
    boolean ruleFallback() {
        return ruleFallback;
    }
}
