package org.lass.learning;

import java.util.List;
import org.lass.features.LabelRule;
import org.lass.grid.SampleGrid;
import org.lass.sampling.BucketGeometry;
import org.lass.sampling.ContrastPolicy;
import org.lass.sampling.GridReplay;
import org.lass.sampling.OraclePolicy;
import org.lass.sampling.RefinePolicy;
import org.lass.sampling.SamplerSettings;

/**
 * Prices a render's learning against Sunflow's rule before paying for it. The first
 * {@link #PROBE} patches (a spread prefix of the patch order) are replayed with the rule and
 * with the oracle (refine exactly where the label says so) at the label threshold that makes the
 * oracle's error there the rule's: the rule's samples minus that oracle's, over the whole image,
 * is about the most a model trained on these labels could save at the rule's quality; a
 * patch's full depth minus the rule's samples there is what each further patch costs beyond the
 * rule; training and the match cost about {@link #TRAINING_SAMPLES} samples' time. Learning goes
 * on only while its cost stays within {@link #SHARE_OF_SAVING} of that saving, with as many
 * patches as the rest of that allowance buys (at least {@link #MIN_PATCHES}); otherwise the
 * render falls back to the rule at once, having paid for the probe alone.
 *
 * <p>Every figure is a sample count, never a time, so the decision, and the image, do not depend
 * on the machine's speed or load.
 */
public final class LearnBudget {
    /** Patches traced before the decision. */
    public static final int PROBE = 8;
    /**
     * The probe's first patches: when even four times the saving they show would not pay for the
     * training ({@link Estimate#plainlyUnpaid}), the probe stops there.
     */
    public static final int EARLY_PROBE = 2;
    /** Fewest patches learning goes on with: 8 to train on and 8 to set the cutoff. */
    public static final int MIN_PATCHES = 16;
    /**
     * What training and the quality match cost, as samples traced in the same time: they take
     * 0.5-1.5 s on one core here, about 100,000 samples of the bench scenes (75,000 a second on
     * one core); a match without training costs a fifth of it.
     */
    public static final long TRAINING_SAMPLES = 100_000;
    /**
     * Share of the oracle's saving the learning may cost: a learned policy keeps about half of
     * it (docs/design.md), so the learning costs at most half of what it is expected to save.
     */
    public static final double SHARE_OF_SAVING = 0.25;

    /**
     * What the probe showed and what it decided.
     *
     * @param ruleSamples the rule's samples on the probe's windows
     * @param oracleSamples the oracle's there
     * @param probed the probe patches the figures come from
     * @param fullSamples the windows' points (full depth)
     * @param possibleSaving the rule's samples minus the oracle's over the image (times the frames the
     *     model serves), estimated
     * @param costPerPatch a patch's full depth beyond the rule's samples, on average
     * @param fixedCost the training and match as samples
     * @param patches patches to trace in all (the probe included); 0 to fall back to the rule
     * @param given whether the count was given (a share the user chose) rather than decided here
     * @param imageRuleSamples the rule's samples over one frame of the image, estimated
     * @param bought the patches the allowance bought ({@code patches} unless the match's aim grew them)
     */
    public record Estimate(int probed, long ruleSamples, long oracleSamples, long fullSamples, double possibleSaving,
                           double costPerPatch, long fixedCost, int patches, boolean given, double imageRuleSamples,
                           int bought) {
        public boolean fallsBack() {
            return patches == 0;
        }

        /** The same figures with a count of patches given instead of decided. */
        public Estimate given(int count) {
            return new Estimate(probed, ruleSamples, oracleSamples, fullSamples, possibleSaving, costPerPatch, fixedCost,
                count, true, imageRuleSamples, count);
        }

        /**
         * The same figures with the {@code probed} patches traced as all there are: the probe settled the
         * learning ({@link Learner#settledByProbe}), whatever the allowance would have bought.
         */
        public Estimate settledAt(int probed) {
            return new Estimate(this.probed, ruleSamples, oracleSamples, fullSamples, possibleSaving, costPerPatch,
                fixedCost, probed, given, imageRuleSamples, probed);
        }

        /** The same figures with the patches grown to {@code count} for the match's aim ({@link Learner#aimPatches}). */
        public Estimate grownTo(int count) {
            return new Estimate(probed, ruleSamples, oracleSamples, fullSamples, possibleSaving, costPerPatch, fixedCost,
                count, given, imageRuleSamples, bought);
        }

        /** Whether the match's aim grew the patches past what the allowance bought. */
        public boolean grown() {
            return patches > bought;
        }

        /** Whether even four times this saving would not pay for the training and the match. */
        public boolean plainlyUnpaid() {
            return 4 * allowance() < fixedCost;
        }

        /** Whether {@code cost} samples are within the allowance ({@link #SHARE_OF_SAVING} of the saving). */
        public boolean pays(double cost) {
            return allowance() >= cost;
        }

        /** The allowance of {@link #SHARE_OF_SAVING} of the possible saving, in samples. */
        public double allowance() {
            return SHARE_OF_SAVING * possibleSaving;
        }
    }

    /** Bisection steps of the oracle's threshold exponent. */
    static final int ORACLE_STEPS = 8;

    private LearnBudget() {
    }

    private static LabelRule scaled(LabelRule rule, double log2) {
        return new LabelRule(rule.kind(), rule.threshold() * Math.pow(2, log2), rule.levelScale());
    }

    /** A policy's summed squared error and samples over the probe's windows: {error, samples}. */
    private static double[] replay(RefinePolicy policy, List<BucketGeometry> geometries, List<SampleGrid> probe,
                                   float[][][] pixels, SamplerSettings s) {
        GridReplay replay = new GridReplay(s, policy);
        double error = 0;
        long samples = 0;
        for (int k = 0; k < probe.size(); k++) {
            GridReplay.Replayed r = replay.replay(probe.get(k), geometries.get(k), pixels[k]);
            error += r.squaredError();
            samples += r.samples();
        }
        return new double[] {error, samples};
    }

    /**
     * Decides from the probe's patches.
     *
     * @param geometries the probe patches' geometry
     * @param probe their full-depth grids, in the same order
     * @param rule the learning's label rule (the oracle's)
     * @param trains whether the learning trains (a match alone costs a fifth of {@link #TRAINING_SAMPLES})
     * @param frames the frames the learned model will render (an animation's first frame learns for all)
     * @param maxPatches the most patches the render would trace
     */
    public static Estimate decide(List<BucketGeometry> geometries, List<SampleGrid> probe, LabelRule rule,
                                  boolean trains, int frames, SamplerSettings s, int maxPatches) {
        float[][][] pixels = new float[probe.size()][1][];
        double[] rule0 = replay(new ContrastPolicy(), geometries, probe, pixels, s);
        double ruleError = rule0[0];
        long ruleSamples = (long) rule0[1];
        // The oracle's error grows with its threshold: the largest threshold (of 1/16 to 16 times the
        // label's, by halving steps in the exponent) whose error stays within the rule's.
        long oracleSamples = ruleSamples;
        double lo = -4;
        double hi = 4;
        double[] at = replay(new OraclePolicy(scaled(rule, lo)), geometries, probe, pixels, s);
        if (at[0] <= ruleError) {
            oracleSamples = (long) at[1];
            for (int step = 0; step < ORACLE_STEPS; step++) {
                double mid = (lo + hi) / 2;
                double[] m = replay(new OraclePolicy(scaled(rule, mid)), geometries, probe, pixels, s);
                if (m[0] <= ruleError) {
                    lo = mid;
                    oracleSamples = (long) m[1];
                } else {
                    hi = mid;
                }
            }
        }
        long fullSamples = 0;
        double windowArea = 0;
        for (BucketGeometry g : geometries) {
            fullSamples += (long) (g.windowX1() - g.windowX0() + 1) * (g.windowY1() - g.windowY0() + 1);
            windowArea += (double) (g.windowX1() - g.windowX0()) * (g.windowY1() - g.windowY0());
        }
        double imageArea = (double) s.imageWidth * s.subpixelsPerPixel * s.imageHeight * s.subpixelsPerPixel;
        double possibleSaving = windowArea == 0 ? 0
            : Math.max(0, ruleSamples - oracleSamples) * imageArea / windowArea * Math.max(1, frames);
        double costPerPatch = probe.isEmpty() ? 0 : Math.max(0, fullSamples - ruleSamples) / (double) probe.size();
        long fixedCost = trains ? TRAINING_SAMPLES : TRAINING_SAMPLES / 5;
        double left = SHARE_OF_SAVING * possibleSaving - fixedCost;
        int patches;
        if (left <= 0 || maxPatches < MIN_PATCHES || probe.isEmpty()) {
            patches = 0;
        } else {
            double affordable = costPerPatch > 0 ? left / costPerPatch : maxPatches;
            patches = affordable < MIN_PATCHES ? 0 : (int) Math.min(maxPatches, Math.floor(affordable));
        }
        double imageRuleSamples = windowArea == 0 ? 0 : ruleSamples * imageArea / windowArea;
        return new Estimate(probe.size(), ruleSamples, oracleSamples, fullSamples, possibleSaving, costPerPatch,
            fixedCost, patches, false, imageRuleSamples, patches);
    }
}
