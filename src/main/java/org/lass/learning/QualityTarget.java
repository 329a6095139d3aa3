package org.lass.learning;

import java.util.function.DoubleFunction;
import java.util.function.Predicate;
import org.lass.sampling.ContrastPolicy;
import org.lass.sampling.FullPolicy;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.SamplerSettings;
import org.lass.sampling.WavePolicy;

/**
 * Renders to a PSNR the user names ({@code --quality DB}) instead of to a threshold: on the
 * held-out full-depth patches of a {@link QualityMatch} it finds, for the learned model (its
 * cutoff) and for Sunflow's rule (its contrast threshold), the setting with the fewest samples
 * whose whole-image PSNR meets the target with the stated confidence, and keeps the cheaper of
 * the two; when neither meets it even refining all it can, the rest of the image renders at full
 * depth, which is the reference and so meets any target.
 *
 * <p>The whole-image bound ({@link #lowerPsnr}): the patches' pixels end at full depth, so
 * they have no error; every other pixel is taken to err as the held-out patches' pixels do on
 * average. Its lower bound is a bootstrap over the patches (each patch one draw: their positions
 * are a spread sample of the image, a patch's pixels are not independent of each other).
 */
public final class QualityTarget {
    /** Confidence that the whole image meets the target. */
    public static final double CONFIDENCE = 0.9;
    /** The rule's contrast scales searched: 2^-6 .. 2^3 times the render's threshold. */
    static final double RULE_LOG2_LO = -6;
    static final double RULE_LOG2_HI = 3;

    /**
     * What renders the rest of the image.
     *
     * @param setting the model's cutoff (LEARNED), the rule's contrast scale (RULE), NaN (FULL)
     * @param family the chosen family's policies replayed on the patches, by u in [0, 1] as the
     *     search ran over them (null for FULL), so that the waves search the same family again
     *     without querying the model anew
     */
    public record Choice(double target, WavePolicy.Kind kind, double setting, DoubleFunction<PolicyFactory> family) {
        /** The policy the rest of the image renders with, for {@code model} (null unless LEARNED). */
        public PolicyFactory policy(PolicyFactory model) {
            return switch (kind) {
                case LEARNED -> model;
                case RULE -> rule(setting);
                case FULL -> s -> new FullPolicy();
            };
        }
    }

    private QualityTarget() {
    }

    /** Sunflow's rule at {@code scale} times the render's contrast threshold. */
    public static PolicyFactory rule(double scale) {
        return ContrastPolicy.scaled(scale);
    }

    /** The rule's contrast scale at u in [0, 1] of its search (more refining at 0). */
    public static double ruleScaleAt(double u) {
        return Math.pow(2, RULE_LOG2_LO + u * (RULE_LOG2_HI - RULE_LOG2_LO));
    }

    /**
     * The PSNR the whole image meets with {@code confidence}, from the patches' errors: the mean
     * squared error of their pixels (summed over RGB, as the sampler's replay measures, so
     * divided by 3 for the per-channel mean) at the bootstrap's quantile, times the share of the
     * image outside every full-depth patch.
     *
     * @param errors each patch's summed squared display-referred error
     * @param pixels each patch's pixels
     * @param restShare the share of the image's pixels outside all full-depth patches, in [0, 1]
     */
    static double lowerPsnr(double[] errors, double[] pixels, double restShare, double confidence) {
        if (errors.length == 0 || errors.length != pixels.length) {
            throw new IllegalArgumentException("an estimate needs the errors and pixels of the same patches");
        }
        if (!(restShare >= 0 && restShare <= 1) || !(confidence >= 0.5 && confidence < 1)) {
            throw new IllegalArgumentException("rest share " + restShare + " or confidence " + confidence + " out of range");
        }
        return psnr(restShare * QualityMatch.ratioQuantile(errors, pixels, confidence) / 3);
    }

    /** The PSNR of a mean squared error per channel, as {@code sampling.QualityProbes} computes it. */
    private static double psnr(double mse) {
        return mse <= 0 ? Double.POSITIVE_INFINITY : 10 * Math.log10(1 / mse);
    }

    /** Sunflow's rule over its contrast scales, by u in [0, 1] (more refining at 0). */
    public static DoubleFunction<PolicyFactory> ruleFamily() {
        return u -> rule(ruleScaleAt(u));
    }

    /**
     * Chooses what renders the rest of the image.
     *
     * @param match the held-out patches (their grids still kept)
     * @param model the learned model, or null to choose between the rule and full depth only
     * @param target the PSNR to meet, dB
     * @param restShare the share of the image outside every full-depth patch
     */
    public static Choice choose(QualityMatch match, LearnedModel model, double target, double restShare,
                                double confidence, SamplerSettings settings) {
        if (!(target > 0) || Double.isInfinite(target)) {
            throw new IllegalArgumentException("a quality target must be a positive number of dB, got " + target);
        }
        double[] pixels = match.bucketPixels();
        Predicate<QualityMatch.Cost> meets = c -> lowerPsnr(c.bucketErrors(), pixels, restShare, confidence) >= target;
        DoubleFunction<PolicyFactory> ruleFamily = ruleFamily();
        QualityMatch.Search rule = match.search(ruleFamily, meets, settings);
        if (model != null) {
            DoubleFunction<PolicyFactory> family = match.replay(model, settings).family();
            QualityMatch.Search learned = match.search(family, meets, settings);
            if (learned.reached() && (!rule.reached() || learned.cost().samples() < rule.cost().samples())) {
                return new Choice(target, WavePolicy.Kind.LEARNED, model.cutoffAt(learned.at()), family);
            }
        }
        if (rule.reached()) {
            return new Choice(target, WavePolicy.Kind.RULE, ruleScaleAt(rule.at()), ruleFamily);
        }
        return new Choice(target, WavePolicy.Kind.FULL, Double.NaN, null);
    }
}
