package org.lass.learning;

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
 * the waves rendered so far, and each wave's choice, the family's setting with fewest samples whose
 * prediction, times the control's ratio of measured to predicted error, keeps the whole image within
 * the allowance (full depth when none does).
 */
final class WaveAllowance {
    private final QualityMatch match;
    private final double patchPixels;
    private final double imagePixels;
    /** The image's summed squared error (RGB summed) at the target. */
    private final double budget;
    /** The error the patches predicted for the pixels rendered so far (since the last {@link #restart}). */
    private double predictedDone;
    private long pixelsDone;
    /** The predicted error per pixel of the last wave's setting (0 for full depth). */
    private double lastPerPixel;
    /** Whether every wave so far took the family's cheapest setting. */
    private boolean cheapest = true;
    private final StringBuilder log = new StringBuilder();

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

    /** Books the pixels rendered since the last wave at that wave's prediction; returns the probes' summed error so far. */
    double advance(QualityProbes.Totals soFar) {
        long rendered = soFar.points();
        predictedDone += lastPerPixel * (rendered - pixelsDone);
        pixelsDone = rendered;
        return soFar.meanError() * rendered;
    }

    /** The prediction booked so far. */
    double predicted() {
        return predictedDone;
    }

    /** The prediction of the whole image: what was booked, and the last wave's setting over the pixels since. */
    double predictedOver(long points) {
        return predictedDone + lastPerPixel * (points - pixelsDone);
    }

    /** Starts booking the prediction afresh (another family renders from here). */
    void restart() {
        predictedDone = 0;
    }

    /**
     * Wave {@code wave}'s policy: the cheapest setting of {@code family} whose predicted error per
     * pixel times {@code ratio} is within what the pixels left may add to {@code measured}, but
     * never aiming below a quarter of the image's mean allowance (the waves' measurements are noisy,
     * and full depth is dear); the last wave drops the patches' grids.
     *
     * @param cutoffAt u of the family to the model's cutoff, or null when the rule's family renders
     * @param modelAt the model's policy at a cutoff (unused for the rule)
     */
    WavePolicy choose(int wave, double ratio, double measured, DoubleFunction<PolicyFactory> family,
                      DoubleUnaryOperator cutoffAt, DoubleFunction<PolicyFactory> modelAt, SamplerSettings s) {
        double floor = budget / (4 * imagePixels);
        double pixelsLeft = imagePixels - pixelsDone;
        double allowed = pixelsLeft > 0 ? Math.max(floor, (budget - measured) / pixelsLeft) : floor;
        QualityMatch.Search found = match.search(family, c -> ratio * perPixel(c) <= allowed, s);
        cheapest &= found.reached() && found.at() == 1;
        WavePolicy chosen;
        if (!found.reached()) {
            lastPerPixel = 0;
            chosen = WavePolicy.full();
            note(String.format(Locale.ROOT, "wave %d: full depth (ratio %.3g)", wave + 1, ratio));
        } else {
            lastPerPixel = perPixel(found.cost());
            double setting = cutoffAt != null ? cutoffAt.applyAsDouble(found.at()) : QualityTarget.ruleScaleAt(found.at());
            chosen = cutoffAt != null ? WavePolicy.learned(setting, modelAt.apply(setting)) : WavePolicy.rule(setting);
            note(String.format(Locale.ROOT, "wave %d: %s %.4g (ratio %.3g)", wave + 1,
                cutoffAt != null ? "cutoff" : "contrast x", setting, ratio));
        }
        if (wave == WaveControl.WAVES.length - 1) {
            match.clear();
        }
        return chosen;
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
