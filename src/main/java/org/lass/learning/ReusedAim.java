package org.lass.learning;

import java.util.Locale;
import java.util.function.DoubleFunction;
import java.util.function.DoubleUnaryOperator;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.QualityProbes;
import org.lass.sampling.SamplerSettings;
import org.lass.sampling.WavePolicy;

/**
 * The waves of a later frame of {@code -anim} to a quality, without full-depth patches of its own:
 * an earlier frame's held-out patches ({@link FrameCarry}) predict the error per pixel of each
 * setting of the family that frame chose, and each wave takes the setting with fewest samples whose
 * prediction, times the ratio of measured to predicted error, keeps the whole image within the
 * target ({@link QualityAim#MARGIN_DB} above it). The first wave takes the ratio the frame before
 * ended with; later ones the ratio this frame's probes measured so far. Full depth renders a wave
 * no setting of the family brings within its allowance.
 */
public final class ReusedAim implements WaveControl {
    private final FrameCarry carry;
    private final QualityMatch match;
    /** u of the family to the model's cutoff, or null when the rule's family renders. */
    private final DoubleUnaryOperator cutoffAt;
    private final DoubleFunction<PolicyFactory> family;
    private final DoubleFunction<PolicyFactory> modelAt;
    private final double patchPixels;
    private final double imagePixels;
    private final double budget;
    private final double startRatio;
    private double predictedDone;
    private long pixelsDone;
    private double lastPerPixel;
    private boolean cheapest = true;
    private final StringBuilder log = new StringBuilder();

    ReusedAim(FrameCarry carry, QualityMatch match, double quality, DoubleUnaryOperator cutoffAt,
              DoubleFunction<PolicyFactory> family, DoubleFunction<PolicyFactory> modelAt, SamplerSettings s) {
        this.carry = carry;
        this.match = match;
        this.cutoffAt = cutoffAt;
        this.family = family;
        this.modelAt = modelAt;
        double p = 0;
        for (double v : match.bucketPixels()) {
            p += v;
        }
        this.patchPixels = p;
        this.imagePixels = (double) s.imageWidth * s.imageHeight;
        this.budget = 3 * imagePixels * Math.pow(10, -(quality + QualityAim.MARGIN_DB) / 10);
        this.startRatio = carry.ratio();
    }

    @Override
    public WavePolicy policy(int wave, QualityProbes.Totals soFar, SamplerSettings s) {
        long rendered = soFar.points();
        predictedDone += lastPerPixel * (rendered - pixelsDone);
        pixelsDone = rendered;
        double measured = soFar.meanError() * rendered;
        double ratio = predictedDone > 0 ? measured / predictedDone : startRatio;
        // As a first frame's waves: never aim below a quarter of the image's mean allowance.
        double floor = budget / (4 * imagePixels);
        double pixelsLeft = imagePixels - rendered;
        double allowed = pixelsLeft > 0 ? Math.max(floor, (budget - measured) / pixelsLeft) : floor;
        QualityMatch.Search found = match.search(family, c -> ratio * perPixel(c) <= allowed, s);
        cheapest &= found.reached() && found.at() == 1;
        String sep = log.length() == 0 ? "" : "; ";
        WavePolicy chosen;
        if (!found.reached()) {
            lastPerPixel = 0;
            chosen = WavePolicy.full();
            log.append(String.format(Locale.ROOT, "%swave %d: full depth (ratio %.3g)", sep, wave + 1, ratio));
        } else {
            lastPerPixel = perPixel(found.cost());
            double setting = cutoffAt != null ? cutoffAt.applyAsDouble(found.at()) : QualityTarget.ruleScaleAt(found.at());
            chosen = cutoffAt != null ? WavePolicy.learned(setting, modelAt.apply(setting)) : WavePolicy.rule(setting);
            log.append(String.format(Locale.ROOT, "%swave %d: %s %.4g (ratio %.3g)", sep, wave + 1,
                cutoffAt != null ? "cutoff" : "contrast x", setting, ratio));
        }
        if (wave == WaveControl.WAVES.length - 1) {
            match.clear();
        }
        return chosen;
    }

    private double perPixel(QualityMatch.Cost c) {
        return patchPixels > 0 ? c.squaredError() / patchPixels : 0;
    }

    /**
     * After the frame: the ratio of what its probes measured to what the waves predicted, over the
     * whole frame, becomes where the next frame starts; returned (infinite for an error where none
     * was predicted, NaN for neither: every wave at full depth).
     */
    public double finish(QualityProbes.Totals all) {
        double predicted = predictedDone + lastPerPixel * (all.points() - pixelsDone);
        double measured = all.meanError() * all.points();
        double ratio = predicted > 0 ? measured / predicted : measured > 0 ? Double.POSITIVE_INFINITY : Double.NaN;
        carry.ratio(ratio);
        return ratio;
    }

    /** The ratio the first wave took (the frame before's). */
    public double startRatio() {
        return startRatio;
    }

    /** What the waves chose, in order. */
    public String log() {
        return log.toString();
    }

    /** Whether every wave took the family's cheapest setting. */
    public boolean cheapest() {
        return cheapest;
    }
}
