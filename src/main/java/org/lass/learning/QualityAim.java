package org.lass.learning;

import java.util.Locale;
import java.util.function.DoubleFunction;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.QualityProbes;
import org.lass.sampling.SamplerSettings;
import org.lass.sampling.WavePolicy;

/**
 * The wave control of a render to a quality: renders the buckets to the target wave by wave. The
 * held-out patches predict the error per pixel of each setting of the chosen family (the model's
 * cutoff, or the rule's contrast); the probes of the waves rendered so far say how far the image's
 * own error is from that prediction (their ratio), and each wave takes the setting with fewest
 * samples whose corrected prediction keeps the whole image within the target, or full depth when
 * none does (a target the family cannot reach: full depth is the reference, so it reaches any).
 */
final class QualityAim implements WaveControl {
    /** The image aims this far above the target (dB), for the error of the last waves' correction. */
    static final double MARGIN_DB = 0.2;
    /**
     * A model whose waves measure more than this times the error the patches predicted is
     * misjudged by them (a wave's own noise is within about a factor of two), and the rest of the
     * image renders with the rule's family instead.
     */
    static final double SWITCH_RATIO = 4;
    /** The learned policy at a cutoff, built when a wave takes it (the model is final by then). */
    private final DoubleFunction<PolicyFactory> learnedPolicy;
    private LearnedModel learned;
    private DoubleFunction<PolicyFactory> replayed;
    private double measuredBase;
    private int familyWave;
    private final WaveAllowance waves;

    /**
     * @param match the held-out patches (dropped after the last wave)
     * @param quality the target PSNR (dB)
     * @param learned the model (null: the rule renders)
     * @param replayed the chosen family replayed on the match patches ({@link QualityTarget.Choice#family})
     * @param learnedPolicy the model's policy at a cutoff, for the waves that take the model
     */
    QualityAim(QualityMatch match, double quality, LearnedModel learned, DoubleFunction<PolicyFactory> replayed,
               DoubleFunction<PolicyFactory> learnedPolicy, SamplerSettings s) {
        this.learned = learned;
        this.replayed = replayed;
        this.learnedPolicy = learnedPolicy;
        this.waves = new WaveAllowance(match, quality, s);
    }

    @Override
    public WavePolicy policy(int wave, QualityProbes.Totals soFar, SamplerSettings s) {
        double measured = waves.advance(soFar);
        double ratio = ratio(wave, measured);
        LearnedModel model = learned;
        return waves.choose(wave, ratio, measured, replayed, model != null ? model::cutoffAt : null, learnedPolicy, s);
    }

    /**
     * The ratio of the error the current family's waves measured to what the patches predicted for
     * them (1 on its first wave); a model measured past {@link #SWITCH_RATIO} hands the rest of the
     * image to the rule's family, from wave {@code wave} on.
     */
    private double ratio(int wave, double measured) {
        double predicted = waves.predicted();
        double since = measured - measuredBase;
        // Error where the patches predicted none is a misjudgement no ratio scales: an infinite one.
        double ratio = wave == familyWave ? 1 : predicted > 0 ? since / predicted
            : since > 0 ? Double.POSITIVE_INFINITY : 1;
        if (learned != null && ratio > SWITCH_RATIO) {
            // The patches misjudge the model here: the rule's family from now on, its ratio measured afresh.
            waves.note(String.format(Locale.ROOT, "wave %d: the model measured %.3g times its prediction, so the rule",
                wave + 1, ratio));
            learned = null;
            replayed = QualityTarget.ruleFamily();
            measuredBase = measured;
            waves.restart();
            familyWave = wave;
            ratio = 1;
        }
        return ratio;
    }

    /** What the waves chose so far, in order. */
    String log() {
        return waves.log();
    }

    /** Whether every wave so far took its family's cheapest setting. */
    boolean cheapest() {
        return waves.cheapest();
    }
}
