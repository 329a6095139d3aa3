package org.lass.learning;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.DoubleFunction;
import java.util.function.DoubleUnaryOperator;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.QualityProbes;
import org.lass.sampling.SamplerSettings;
import org.lass.sampling.WavePolicy;

/**
 * What a render's waves to a quality share, whoever corrects their prediction ({@link QualityAim}
 * in the frame that learned, {@link ReusedAim} in a later frame): the image's error allowance at
 * the target ({@link QualityAim#MARGIN_DB} above it), the error the held-out patches predicted for
 * the waves rendered so far, what each wave's probes measured, and each wave's choice: the family's
 * setting with fewest samples whose prediction, times the control's ratio of measured to predicted
 * error, keeps the whole image within the allowance (full depth when none does).
 *
 * <p>Where the rule's waves measured error and the patches predicted none (patches that missed
 * every feature the probes find), no ratio corrects the prediction: the rule's waves then aim by
 * what they measured ({@link #measuredLaw}).
 */
final class WaveAllowance {
    /**
     * How the rule's error per pixel is taken to fall with its contrast scale s, from a wave's scale
     * to another, where the waves' own measurements aim: as s (refining) and as s squared
     * (coarsening). An unrefined node's error is bounded by about the threshold, and the nodes the
     * threshold leaves grow with it: between the two, each bound the cautious side of its direction.
     */
    static final double REFINING_POWER = 1;
    static final double COARSENING_POWER = 2;

    private final QualityMatch match;
    private final double patchPixels;
    private final double imagePixels;
    /** The image's summed squared error (RGB summed) at the target. */
    private final double budget;
    /** The waves rendered so far, in order, and the one being rendered last. */
    private final List<Wave> rendered = new ArrayList<>();
    /** The family the waves render with from which wave on ({@link #restart}). */
    private int familyStart;
    private long pixelsDone;
    private double measuredDone;
    /** Whether every wave so far took the family's cheapest setting. */
    private boolean cheapest = true;
    private final StringBuilder log = new StringBuilder();

    /**
     * One wave: its policy, the patches' prediction of its error per pixel, and, once the next wave
     * is set, its pixels and what its probes measured.
     */
    private static final class Wave {
        final WavePolicy policy;
        final double perPixel;
        long pixels;
        double measured;

        Wave(WavePolicy policy, double perPixel) {
            this.policy = policy;
            this.perPixel = perPixel;
        }

        /** The rule's contrast scale, or NaN. */
        double scale() {
            return policy.kind() == WavePolicy.Kind.RULE ? policy.setting() : Double.NaN;
        }
    }

    WaveAllowance(QualityMatch match, double quality, SamplerSettings s) {
        this.match = match;
        double p = 0;
        for (double v : match.bucketPixels()) {
            p += v;
        }
        this.patchPixels = p;
        this.imagePixels = (double) s.imageWidth * s.imageHeight;
        this.budget = 3 * imagePixels * Math.pow(10, -(quality + QualityAim.MARGIN_DB) / 10);
    }

    /** Books the pixels and the probes' error since the last wave to that wave; returns the probes' summed error so far. */
    double advance(QualityProbes.Totals soFar) {
        long points = soFar.points();
        double measured = soFar.meanError() * points;
        if (!rendered.isEmpty()) {
            Wave last = rendered.get(rendered.size() - 1);
            last.pixels += points - pixelsDone;
            last.measured += measured - measuredDone;
        }
        pixelsDone = points;
        measuredDone = measured;
        return measured;
    }

    /** The prediction booked for the waves of the current family so far. */
    double predicted() {
        double p = 0;
        for (int w = familyStart; w < rendered.size(); w++) {
            p += rendered.get(w).perPixel * rendered.get(w).pixels;
        }
        return p;
    }

    /** The prediction of the whole image: what was booked, and the last wave's setting over the pixels since. */
    double predictedOver(long points) {
        double last = rendered.isEmpty() ? 0 : rendered.get(rendered.size() - 1).perPixel;
        return predicted() + last * (points - pixelsDone);
    }

    /** Starts booking the prediction afresh (another family renders from here). */
    void restart() {
        familyStart = rendered.size();
    }

    /**
     * Wave {@code wave}'s policy: the cheapest setting of {@code family} whose predicted error per
     * pixel times {@code ratio} is within what the pixels left may add to {@code measured}, but
     * never aiming below a quarter of the image's mean allowance (the waves' measurements are noisy,
     * and full depth is dear); the rule's by its waves' measurements when {@code ratio} is infinite
     * (the patches predicted no error where the waves measured some); the last wave drops the
     * patches' grids.
     *
     * @param cutoffAt u of the family to the model's cutoff, or null when the rule's family renders
     * @param modelAt the model's policy at a cutoff (unused for the rule)
     */
    WavePolicy choose(int wave, double ratio, double measured, DoubleFunction<PolicyFactory> family,
                      DoubleUnaryOperator cutoffAt, DoubleFunction<PolicyFactory> modelAt, SamplerSettings s) {
        double floor = budget / (4 * imagePixels);
        double pixelsLeft = imagePixels - pixelsDone;
        double allowed = pixelsLeft > 0 ? Math.max(floor, (budget - measured) / pixelsLeft) : floor;
        boolean byMeasure = cutoffAt == null && Double.isInfinite(ratio) && measuredLaw(1) > 0;
        Choice found = byMeasure ? byMeasure(allowed, family, s)
            : patches(family, c -> ratio * perPixel(c) <= allowed, s);
        WavePolicy chosen = policy(found, cutoffAt, modelAt);
        rendered.add(new Wave(chosen, found.perPixel));
        cheapest &= found.reached && found.u == 1;
        note(String.format(Locale.ROOT, "wave %d: %s (ratio %.3g%s)", wave + 1, describe(chosen), ratio,
            byMeasure ? ", aimed by the waves' probes" : ""));
        if (wave == WaveControl.WAVES.length - 1) {
            match.clear();
        }
        return chosen;
    }

    /** A setting found: u of the family (NaN for full depth), and the patches' prediction of its error per pixel. */
    private record Choice(boolean reached, double u, double perPixel) {
        static final Choice FULL = new Choice(false, Double.NaN, 0);
    }

    private Choice patches(DoubleFunction<PolicyFactory> family, java.util.function.Predicate<QualityMatch.Cost> within,
                           SamplerSettings s) {
        QualityMatch.Search found = match.search(family, within, s);
        return found.reached() ? new Choice(true, found.at(), perPixel(found.cost())) : Choice.FULL;
    }

    /**
     * The rule's coarsest scale whose error per pixel by the waves' measurements ({@link #measuredLaw})
     * is within {@code allowed}, by bisection over u as {@link QualityMatch#search}; full depth when
     * none is.
     */
    private Choice byMeasure(double allowed, DoubleFunction<PolicyFactory> family, SamplerSettings s) {
        if (measuredLaw(QualityTarget.ruleScaleAt(0)) > allowed) {
            return Choice.FULL;
        }
        double lo = 0;
        double hi = 1;
        if (measuredLaw(QualityTarget.ruleScaleAt(1)) <= allowed) {
            lo = 1;
        } else {
            for (int k = 0; k < QualityMatch.SEARCH_STEPS; k++) {
                double mid = (lo + hi) / 2;
                if (measuredLaw(QualityTarget.ruleScaleAt(mid)) <= allowed) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
        }
        return new Choice(true, lo, perPixel(match.cost(family.apply(lo), s)));
    }

    /**
     * The rule's error per pixel at contrast scale {@code scale} by what its waves of the current
     * family measured: each wave's pixels carried from its own scale to this one as {@link
     * #REFINING_POWER} or {@link #COARSENING_POWER} of their ratio, the measured error over the
     * pixels so carried. 0 when no rule wave has measured any error.
     */
    double measuredLaw(double scale) {
        double measured = 0;
        double carried = 0;
        for (int w = familyStart; w < rendered.size(); w++) {
            Wave wave = rendered.get(w);
            if (wave.pixels == 0 || Double.isNaN(wave.scale())) {
                continue;
            }
            double power = scale < wave.scale() ? REFINING_POWER : COARSENING_POWER;
            measured += wave.measured;
            carried += wave.pixels * Math.pow(wave.scale() / scale, power);
        }
        return carried > 0 ? measured / carried : 0;
    }

    private WavePolicy policy(Choice found, DoubleUnaryOperator cutoffAt, DoubleFunction<PolicyFactory> modelAt) {
        if (!found.reached) {
            return WavePolicy.full();
        }
        if (cutoffAt != null) {
            double cutoff = cutoffAt.applyAsDouble(found.u);
            return WavePolicy.learned(cutoff, modelAt.apply(cutoff));
        }
        return WavePolicy.rule(QualityTarget.ruleScaleAt(found.u));
    }

    private static String describe(WavePolicy p) {
        return switch (p.kind()) {
            case FULL -> "full depth";
            case RULE -> String.format(Locale.ROOT, "contrast x %.4g", p.setting());
            case LEARNED -> String.format(Locale.ROOT, "cutoff %.4g", p.setting());
        };
    }

    /** Predicted summed squared error per pixel (RGB summed) of a setting, from the held-out patches. */
    private double perPixel(QualityMatch.Cost c) {
        return patchPixels > 0 ? c.squaredError() / patchPixels : 0;
    }

    /** Adds a line to the waves' log. */
    void note(String text) {
        log.append(log.length() == 0 ? "" : "; ").append(text);
    }

    String log() {
        return log.toString();
    }

    boolean cheapest() {
        return cheapest;
    }
}
