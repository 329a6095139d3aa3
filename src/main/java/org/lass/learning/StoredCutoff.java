package org.lass.learning;

import org.lass.sampling.PolicyFactory;
import org.lass.sampling.SamplerSettings;
import org.lass.training.RenderDefaults;

/**
 * Whether a stored model's cutoff can render another view of its set without a match of its own
 * (issue 32: a second invocation from the model store pays its aim, not new references). The cutoff
 * was matched to the rule's error on the held-out patches of the render that learned it; a hit
 * traces only the probe's patches (which it traces anyway, to price the render) and replays the
 * rule and the model at that cutoff on them. The cutoff is kept unless they show it misjudges this
 * image: with the match's own confidence ({@link RenderDefaults#MATCH_CONFIDENCE}) its error over
 * the rule's beyond {@code --learn}'s promise ({@link #PROMISE_DB} under the rule's PSNR), at
 * least {@link EarlyCheck#EARLY_LOSS} times the rule's samples there (plainly dearer, the early
 * check's measure), or at least the rule's samples for at least its error (the rule dominates it
 * there). Only then does the hit trace the rest of the patches and let the probe's budget decide
 * between them and the rule, as a match without a store does. A kept cutoff renders even where the
 * budget would not buy a learning: the model is paid for, and the probe was all its price.
 *
 * <p>A one-sided bound over the probe's few patches is wide, so the check catches a cutoff that is
 * plainly off, not one a little off: what it keeps rests, as an animation's later frames do, on the
 * learning render's match, and on the rule's error being spread over the views of one set alike.
 */
public final class StoredCutoff {
    /** {@code --learn}'s promise: the image never more than this many dB under the rule's PSNR. */
    public static final double PROMISE_DB = 0.5;
    /** The promise as a factor on the squared error: 10^(0.5/10). */
    static final double PROMISE_ERROR_RATIO = Math.pow(10, PROMISE_DB / 10);

    /**
     * What the probe's patches showed of the stored cutoff.
     *
     * @param cutoff the stored cutoff
     * @param patches the probe's patches replayed
     * @param error the model's squared error on them at the cutoff
     * @param ruleError the rule's there
     * @param lowerRatio the lower bound, at the match's confidence, of the model's error over the
     *     rule's (bootstrap over the patches; 0 when neither errs, infinite when only the model does)
     * @param sampleRatio the model's samples over the rule's on them
     * @param kept whether the cutoff renders the buckets (else the hit matches on more patches)
     */
    public record Check(double cutoff, int patches, double error, double ruleError, double lowerRatio,
                        double sampleRatio, boolean kept) {
    }

    private StoredCutoff() {
    }

    /**
     * Replays the rule and {@code model} at {@code cutoff} on the patches {@code match} kept (the
     * probe's) and decides; the figures are sample counts and errors of the patches alone, so the
     * decision does not depend on the threads or the machine.
     */
    static Check check(QualityMatch match, LearnedModel model, double cutoff, PolicyFactory rule,
                       SamplerSettings settings) {
        QualityMatch.Cost ruleCost = match.cost(rule, settings);
        QualityMatch.Cost cost = match.replayedCost(model, cutoff, settings);
        double lower = QualityMatch.ratioQuantile(cost.bucketErrors(), ruleCost.bucketErrors(),
            1 - RenderDefaults.MATCH_CONFIDENCE);
        double sampleRatio = cost.samples() / (double) Math.max(1, ruleCost.samples());
        boolean kept = decide(lower, sampleRatio, cost.squaredError() >= ruleCost.squaredError());
        return new Check(cutoff, match.buckets(), cost.squaredError(), ruleCost.squaredError(), lower, sampleRatio,
            kept);
    }

    /**
     * The rule of {@link #check} on its figures: kept unless beyond the promise, plainly dearer, or
     * dominated by the rule on the patches (at least its samples for at least its error).
     *
     * @param noBetter whether the model's error on the patches is at least the rule's
     */
    static boolean decide(double lowerRatio, double sampleRatio, boolean noBetter) {
        return !(lowerRatio > PROMISE_ERROR_RATIO) && sampleRatio < EarlyCheck.EARLY_LOSS
            && !(sampleRatio >= 1 && noBetter);
    }
}
