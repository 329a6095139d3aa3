package org.lass.gui;

import java.nio.file.Path;

import org.lass.features.LabelKind;
import org.lass.model.ModelFile;
import org.lass.render.Checks;
import org.lass.sampling.LearnedPolicy;
import org.lass.sampling.Policies;
import org.lass.sampling.PolicyFactory;

/**
 * Which refine policy a preview renders with: a built-in one by name, a learned model, or the
 * full policy standing in for a training pass (training itself runs from the command line).
 *
 * @param policyName full, contrast or oracle for a named policy; "learned" or "full" otherwise
 * @param model the loaded model for the learned policy, else null
 * @param trainTarget the model file a training run would write ({@code --train}), else null
 * @param threshold the oracle's label threshold T
 * @param cutoff the learned policy's probability cutoff
 */
public record PolicyChoice(String policyName, ModelFile model, Path trainTarget, double threshold, double cutoff,
        LabelKind label) {
    /** Label threshold when none is given (DESIGN.md). */
    public static final double DEFAULT_THRESHOLD = org.lass.training.RenderDefaults.THRESHOLD;
    /** Probability cutoff of the learned policy when none is given. */
    public static final double DEFAULT_CUTOFF = org.lass.training.RenderDefaults.CUTOFF;
    /** {@code --learn}: full-depth patches, the probe, training, then the buckets ({@link LearnPreview}). */
    public static final String LEARN = "learn";
    /** Sunflow's progressive sampler, for a quick look (no lass sampler, no sample counts). */
    public static final String IPR = "ipr";

    /** A choice with the paper's {@code mean} label. */
    public PolicyChoice(String policyName, ModelFile model, Path trainTarget, double threshold, double cutoff) {
        this(policyName, model, trainTarget, threshold, cutoff, LabelKind.MEAN);
    }

    public PolicyChoice {
        if (label == null) {
            label = LabelKind.MEAN;
        }
        String problem = thresholdProblem(threshold);
        if (problem == null) {
            problem = cutoffProblem(cutoff);
        }
        if (problem != null) {
            throw new IllegalArgumentException(problem);
        }
        if (model == null && trainTarget == null && !policyName.equals(LEARN) && !policyName.equals(IPR)) {
            // Fails now, with the list of names, for an unknown policy.
            Policies.factory(policyName, new org.lass.features.LabelRule(label, threshold,
                org.lass.features.LabelRule.DEFAULT_LEVEL_SCALE));
        }
    }

    /** What is wrong with a {@code --threshold} value, or null ({@link Checks#thresholdProblem}). */
    static String thresholdProblem(double threshold) {
        return Checks.thresholdProblem(threshold);
    }

    /** What is wrong with a {@code --cutoff} value, or null. */
    static String cutoffProblem(double cutoff) {
        return !(cutoff >= 0 && cutoff <= 1) ? "--cutoff must be in [0, 1], got " + cutoff : null;
    }

    /** A built-in policy with the oracle's label kind: full, contrast or oracle. */
    public static PolicyChoice named(String name, double threshold, LabelKind label) {
        return new PolicyChoice(name, null, null, threshold, DEFAULT_CUTOFF, label);
    }

    /** A built-in policy: full, contrast or oracle. */
    public static PolicyChoice named(String name, double threshold) {
        return new PolicyChoice(name, null, null, threshold, DEFAULT_CUTOFF);
    }

    /** The learned policy of a loaded model. */
    public static PolicyChoice learned(ModelFile model, double cutoff) {
        return new PolicyChoice("learned", model, null, DEFAULT_THRESHOLD, cutoff);
    }

    /** The full policy, as the training pass renders, with a note on how to train. */
    public static PolicyChoice training(Path target, double threshold) {
        return new PolicyChoice("full", null, target, threshold, DEFAULT_CUTOFF);
    }

    /** {@code render --learn}'s two phases, with its defaults. */
    public static PolicyChoice learn() {
        return new PolicyChoice(LEARN, null, null, LearnPreview.THRESHOLD, LearnPreview.CUTOFF);
    }

    /** Sunflow's progressive {@code ipr} sampler. */
    public static PolicyChoice ipr() {
        return new PolicyChoice(IPR, null, null, DEFAULT_THRESHOLD, DEFAULT_CUTOFF);
    }

    /** Whether this is {@code --learn}. */
    public boolean isLearn() {
        return model == null && trainTarget == null && policyName.equals(LEARN);
    }

    /** Whether this is Sunflow's progressive sampler. */
    public boolean isIpr() {
        return model == null && trainTarget == null && policyName.equals(IPR);
    }

    /** The default: Sunflow's contrast rule. */
    public static PolicyChoice defaults() {
        return named("contrast", DEFAULT_THRESHOLD);
    }

    /**
     * The policy factory for a render at {@code aa minDepth maxDepth}.
     *
     * @throws org.lass.model.ModelMismatchException when the model does not fit these depths
     */
    public PolicyFactory factory(int minDepth, int maxDepth) {
        if (isLearn() || isIpr()) {
            throw new IllegalStateException(policyName + " has no single refine policy");
        }
        if (model != null) {
            model.checkFits(minDepth, maxDepth, null, null, null);
            return LearnedPolicy.factory(model.schema(), model.backend(true), cutoff, model.labels().levelScale(),
                model.labels().cutoffSpread());
        }
        return Policies.factory(policyName, rule());
    }

    /** The oracle's label rule: Sunflow's doubling of the threshold per level, as the CLI's default. */
    private org.lass.features.LabelRule rule() {
        return new org.lass.features.LabelRule(label, threshold, org.lass.features.LabelRule.DEFAULT_LEVEL_SCALE);
    }

    /** A short description for the title bar. */
    public String describe() {
        if (model != null) {
            return "learned " + (model.path() == null ? "model" : model.path().getFileName())
                    + " (cutoff " + cutoff + ")";
        }
        if (isLearn()) {
            return "learn (full-depth 8x8 patches on " + LearnPreview.SHARE + " of the pixels, 32 to 96 of them, REPTree, cutoff matched to contrast)";
        }
        if (isIpr()) {
            return "ipr (Sunflow's progressive sampler)";
        }
        if (policyName.equals("oracle")) {
            return "oracle (" + label.id() + " label, T " + threshold + ")";
        }
        return policyName;
    }

    /** The standing note for the status line, or null. */
    public String note() {
        if (trainTarget == null) {
            return null;
        }
        return "training pass shown with the full policy; train from the command line: ./lass render SCENE --train "
                + trainTarget;
    }
}
