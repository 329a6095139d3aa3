package org.lass.learning;

import org.lass.features.LabelRule;
import org.lass.model.ModelFile;
import org.lass.model.RefineClassifier;
import org.lass.sampling.LearnedPolicy;
import org.lass.sampling.Policies;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.QualityProbes;
import org.lass.sampling.RenderPlan;
import org.lass.sampling.SamplerSettings;
import org.lass.sampling.WavePolicy;

/**
 * What a frame of {@code -anim} that learned (or matched a model on its full-depth patches) hands
 * the frames after it, so that they trace no full-depth patches and train nothing: the model with
 * the cutoff and spread it rendered with, or the rule when the match found the model dearer; and,
 * for a render to a quality, the held-out patches its match kept with the family it chose. Those
 * patches predict each setting's error; a later frame's waves correct the prediction with what
 * the frame's own probes measure ({@link ReusedAim}), starting from the ratio of measured to
 * predicted error the frame before it ended with.
 *
 * <p>A frame's probes show the patches misjudge it ({@link #misjudges}) when its estimate's
 * interval lies farther from the target than its own width, or its measured error is more than four
 * times (or under a quarter of) what the patches predicted: the next frame then matches the model
 * on full-depth patches of its own again, and hands those on.
 */
public final class FrameCarry {
    private final int frame;
    private final ModelFile model;
    private final RefineClassifier backend;
    private final double cutoff;
    private final boolean ruleFallback;
    private final Double quality;
    private final QualityMatch match;
    private final QualityTarget.Choice choice;
    private final LearnedModel aimedModel;
    private final boolean needsReferences;
    private volatile double ratio = 1;

    private FrameCarry(int frame, LearningOutcome o, Double quality) {
        this.frame = frame;
        this.model = o.model();
        this.backend = o.backend();
        this.cutoff = o.cutoff();
        this.ruleFallback = o.ruleFallback();
        this.quality = quality;
        this.match = o.keptMatch();
        this.choice = o.target();
        this.aimedModel = o.aimedModel();
        this.needsReferences = quality != null && (match == null || choice == null
            || choice.kind() == WavePolicy.Kind.FULL || match.buckets() == 0);
    }

    /**
     * What {@code learning} (the render of {@code frame}) hands on, or null when it has no model (the
     * probe sent the frame to the rule before training): the next frame then learns as the first did.
     */
    public static FrameCarry of(int frame, InRenderLearning learning, Double quality) {
        LearningOutcome o = learning.outcome();
        if (o.model() == null || o.backend() == null) {
            return null;
        }
        return new FrameCarry(frame, o, quality);
    }

    /**
     * Whether the next frame must match the model on full-depth patches of its own: a render to a
     * quality whose patches chose full depth (neither family met the target on them) predicts no
     * setting's error, so there is nothing to aim from.
     */
    public boolean needsReferences() {
        return needsReferences;
    }

    /** The frame whose patches this carries. */
    public int frame() {
        return frame;
    }

    public ModelFile model() {
        return model;
    }

    public RefineClassifier backend() {
        return backend;
    }

    /** The cutoff the frame rendered with (the one a frame without a target renders with). */
    public double cutoff() {
        return cutoff;
    }

    /** Whether the rule renders instead of the model: the frame's match found the model dearer at its quality. */
    public boolean ruleFallback() {
        return quality == null || choice == null ? ruleFallback : choice.kind() == WavePolicy.Kind.RULE;
    }

    /** The PSNR the frames render to, or null (to the rule's quality, at the frame's cutoff). */
    public Double quality() {
        return quality;
    }

    /** The ratio of measured to predicted error the last frame that rendered with this ended with (1 before any). */
    public double ratio() {
        return ratio;
    }

    void ratio(double measured) {
        if (measured > 0 && Double.isFinite(measured)) {
            ratio = measured;
        }
    }

    /** A later frame's policy without a target: the model at this frame's cutoff, or the rule. */
    public PolicyFactory policy(LabelRule rule) {
        return ruleFallback() ? Policies.factory("contrast", rule) : modelAt(cutoff);
    }

    private PolicyFactory modelAt(double at) {
        return LearnedPolicy.factory(model.schema(), backend, at, model.labels().levelScale(),
            model.labels().cutoffSpread());
    }

    /**
     * A later frame's aim to the quality: its buckets in waves, each set from the kept patches'
     * prediction corrected by the frame's probes so far; no patch is traced.
     */
    public ReusedAim aim(SamplerSettings s) {
        if (quality == null || needsReferences) {
            throw new IllegalStateException("a frame without a quality target renders at its cutoff, and one whose"
                + " patches chose full depth matches on its own");
        }
        boolean learned = choice.kind() == WavePolicy.Kind.LEARNED && aimedModel != null;
        return new ReusedAim(this, match.sharing(), quality, learned ? aimedModel::cutoffAt : null, choice.family(),
            this::modelAt, s);
    }

    /** The plan of a later frame to a quality: {@link #aim}'s waves, no patches first. */
    public static RenderPlan waves(ReusedAim aim) {
        return new RenderPlan() {
            @Override
            public String describe() {
                return "no full-depth patches: the buckets in waves aimed by the probes";
            }

            @Override
            public Throwable render(org.lass.sampling.BucketPhases phases) {
                SamplerSettings s = phases.settings();
                org.lass.sampling.PhaseStats none = new org.lass.sampling.PhaseStats(0, 0,
                    new org.lass.sampling.RenderCounters(s.levelOf(s.maxStep), s.decisionLevels()), 0);
                return WavePhase.render(aim, none, 0, phases, new org.lass.sampling.PatchSamples());
            }
        };
    }

    /**
     * Whether a frame's probes show the carried patches misjudge it: the target lies outside the
     * estimate's interval by more than the interval's width (the image is plainly under it, or plainly
     * over it unless every wave took its family's cheapest setting, where no aim could have spent
     * less), or the error the probes measured over the frame is more than {@link
     * QualityAim#SWITCH_RATIO} times, or less than its inverse, what the patches predicted (a wave's
     * own noise is within about a factor of two: beyond that the prediction, not the noise, is off).
     *
     * @param ratio measured over predicted error over the frame ({@link ReusedAim#finish}); NaN for none
     */
    public static boolean misjudges(QualityProbes.Estimate e, double target, boolean cheapest, double ratio) {
        if (ratio > QualityAim.SWITCH_RATIO || ratio < 1 / QualityAim.SWITCH_RATIO) {
            return true;
        }
        double width = e.upperPsnr() - e.lowerPsnr();
        if (!Double.isFinite(width)) {
            return false;
        }
        boolean below = target > e.upperPsnr() + width;
        boolean above = target < e.lowerPsnr() - width;
        return below || (above && !cheapest);
    }
}
