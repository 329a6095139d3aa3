package org.lass.learning;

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
    /** u of the family to the model's cutoff, or null when the rule's family renders. */
    private final DoubleUnaryOperator cutoffAt;
    private final DoubleFunction<PolicyFactory> family;
    private final DoubleFunction<PolicyFactory> modelAt;
    private final double startRatio;
    private final WaveAllowance waves;

    ReusedAim(FrameCarry carry, QualityMatch match, double quality, DoubleUnaryOperator cutoffAt,
              DoubleFunction<PolicyFactory> family, DoubleFunction<PolicyFactory> modelAt, SamplerSettings s) {
        this.carry = carry;
        this.cutoffAt = cutoffAt;
        this.family = family;
        this.modelAt = modelAt;
        this.waves = new WaveAllowance(match, quality, s);
        this.startRatio = carry.ratio();
    }

    @Override
    public WavePolicy policy(int wave, QualityProbes.Totals soFar, SamplerSettings s) {
        double measured = waves.advance(soFar);
        double predicted = waves.predicted();
        double ratio = predicted > 0 ? measured / predicted : startRatio;
        return waves.choose(wave, ratio, measured, family, cutoffAt, modelAt, s);
    }

    /**
     * After the frame: the ratio of what its probes measured to what the waves predicted, over the
     * whole frame, becomes where the next frame starts; returned (infinite for an error where none
     * was predicted, NaN for neither: every wave at full depth).
     */
    public double finish(QualityProbes.Totals all) {
        double predicted = waves.predictedOver(all.points());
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
        return waves.log();
    }

    /** Whether every wave took the family's cheapest setting. */
    public boolean cheapest() {
        return waves.cheapest();
    }
}
