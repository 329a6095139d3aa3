package org.lass.sampling;

import java.util.Locale;
import java.util.Map;
import java.util.function.DoubleFunction;
import java.util.function.Predicate;
import org.lass.grid.SampleGrid;

/**
 * Renders to a PSNR the user names ({@code --quality DB}) instead of to a threshold: on the
 * held-out full-depth patches of a {@link QualityMatch} it finds, for the learned model (its
 * cutoff) and for Sunflow's rule (its contrast threshold), the setting with the fewest samples
 * whose whole-image PSNR meets the target with the stated confidence, and keeps the cheaper of
 * the two; when neither meets it even refining all it can, the rest of the image renders at full
 * depth, which is the reference and so meets any target.
 *
 * <p>The whole-image estimate ({@link #estimate}): the patches' pixels end at full depth, so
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

    /** Which policy renders the buckets after the patches. */
    public enum Kind {
        LEARNED, RULE, FULL
    }

    /**
     * An estimate of the whole image's PSNR (peak 1, against the full-depth render).
     *
     * @param psnr the point estimate
     * @param lowerPsnr the bound the whole image meets with {@code confidence}
     * @param patches the patches it comes from
     */
    public record Estimate(double psnr, double lowerPsnr, double confidence, int patches) {
        /** "46.10 dB (at least 45.20 dB at 90% confidence, 48 patches)". */
        public String text() {
            return String.format(Locale.ROOT, "%s (at least %s at %.0f%% confidence, %d patches)", db(psnr), db(lowerPsnr),
                100 * confidence, patches);
        }

        public static String db(double v) {
            return Double.isInfinite(v) ? "inf dB" : String.format(Locale.ROOT, "%.2f dB", v);
        }
    }

    /**
     * What renders the rest of the image, and why.
     *
     * @param setting the model's cutoff (LEARNED), the rule's contrast scale (RULE), NaN (FULL)
     * @param estimate the chosen policy's estimate; for FULL, the most refining candidate's
     * @param samples the chosen policy's samples on the patches (FULL: every point)
     * @param learnedSamples the model's samples at its setting, or -1 when it did not reach the target
     *     (or there was no model)
     * @param ruleSamples the rule's, or -1 when it did not reach the target
     */
    public record Choice(double target, Kind kind, double setting, Estimate estimate, long samples, long learnedSamples,
                         long ruleSamples) {
        /** The policy the rest of the image renders with, for {@code model} (null unless LEARNED). */
        public PolicyFactory policy(PolicyFactory model) {
            return switch (kind) {
                case LEARNED -> model;
                case RULE -> rule(setting);
                case FULL -> s -> new FullPolicy();
            };
        }

        /** Whether a policy short of full depth met the target on the patches. */
        public boolean reached() {
            return kind != Kind.FULL;
        }
    }

    private QualityTarget() {
    }

    /** Sunflow's rule at {@code scale} times the render's contrast threshold. */
    public static PolicyFactory rule(double scale) {
        float f = (float) scale;
        return s -> new ContrastPolicy(f);
    }

    /** The rule's contrast scale at u in [0, 1] of its search (more refining at 0). */
    public static double ruleScaleAt(double u) {
        return Math.pow(2, RULE_LOG2_LO + u * (RULE_LOG2_HI - RULE_LOG2_LO));
    }

    /**
     * The whole image's PSNR from the patches' errors: the mean squared error of their pixels
     * (summed over RGB, as {@link BucketRefiner} measures, so divided by 3 for the per-channel
     * mean), times the share of the image outside every full-depth patch.
     *
     * @param errors each patch's summed squared display-referred error
     * @param pixels each patch's pixels
     * @param restShare the share of the image's pixels outside all full-depth patches, in [0, 1]
     */
    public static Estimate estimate(double[] errors, double[] pixels, double restShare, double confidence) {
        if (errors.length == 0 || errors.length != pixels.length) {
            throw new IllegalArgumentException("an estimate needs the errors and pixels of the same patches");
        }
        if (!(restShare >= 0 && restShare <= 1) || !(confidence >= 0.5 && confidence < 1)) {
            throw new IllegalArgumentException("rest share " + restShare + " or confidence " + confidence + " out of range");
        }
        double e = 0;
        double p = 0;
        for (int i = 0; i < errors.length; i++) {
            e += errors[i];
            p += pixels[i];
        }
        double mse = restShare * e / (3 * p);
        double high = restShare * QualityMatch.ratioQuantile(errors, pixels, confidence) / 3;
        return new Estimate(psnr(mse), psnr(high), confidence, errors.length);
    }

    static double psnr(double mse) {
        return mse <= 0 ? Double.POSITIVE_INFINITY : 10 * Math.log10(1 / mse);
    }

    /**
     * Chooses what renders the rest of the image.
     *
     * @param match the held-out patches (their grids still kept)
     * @param model the learned model, or null to choose between the rule and full depth only
     * @param target the PSNR to meet, dB
     * @param restShare the share of the image outside every full-depth patch
     */
    public static Choice choose(QualityMatch match, QualityMatch.LearnedModel model, double target, double restShare,
                                double confidence, SamplerSettings settings) {
        if (!(target > 0) || Double.isInfinite(target)) {
            throw new IllegalArgumentException("a quality target must be a positive number of dB, got " + target);
        }
        double[] pixels = match.bucketPixels();
        Predicate<QualityMatch.Cost> meets = c -> estimate(c.bucketErrors(), pixels, restShare, confidence).lowerPsnr()
            >= target;
        QualityMatch.Search rule = match.search(u -> rule(ruleScaleAt(u)), meets, settings);
        QualityMatch.Search learned = null;
        if (model != null) {
            Map<SampleGrid, double[][]> outputs = match.modelOutputs(model, settings);
            DoubleFunction<PolicyFactory> family = QualityMatch.learnedFamily(model, outputs);
            learned = match.search(family, meets, settings);
        }
        long ruleSamples = rule.reached() ? rule.cost().samples() : -1;
        long learnedSamples = learned != null && learned.reached() ? learned.cost().samples() : -1;
        if (learnedSamples >= 0 && (ruleSamples < 0 || learnedSamples < ruleSamples)) {
            return new Choice(target, Kind.LEARNED, model.cutoffAt(learned.at()),
                estimate(learned.cost().bucketErrors(), pixels, restShare, confidence), learnedSamples, learnedSamples,
                ruleSamples);
        }
        if (ruleSamples >= 0) {
            return new Choice(target, Kind.RULE, ruleScaleAt(rule.at()),
                estimate(rule.cost().bucketErrors(), pixels, restShare, confidence), ruleSamples, learnedSamples,
                ruleSamples);
        }
        QualityMatch.Cost closest = learned != null && learned.cost().squaredError() < rule.cost().squaredError()
            ? learned.cost() : rule.cost();
        QualityMatch.Cost full = match.cost(s -> new FullPolicy(), settings);
        return new Choice(target, Kind.FULL, Double.NaN, estimate(closest.bucketErrors(), pixels, restShare, confidence),
            full.samples(), learnedSamples, ruleSamples);
    }
}
