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
    private final QualityMatch match;
    /** The learned policy at a cutoff, built when a wave takes it (the model is final by then). */
    private final DoubleFunction<PolicyFactory> learnedPolicy;
    private LearnedModel learned;
    private DoubleFunction<PolicyFactory> replayed;
    private double measuredBase;
    private int familyWave;
    private final double[] pixels;
    private final double budget;
    private final double imagePixels;
    private double predictedDone;
    private long pixelsDone;
    private double lastPerPixel;
    /** Whether every wave so far took the family's cheapest setting. */
    private boolean cheapest = true;
    private final StringBuilder log = new StringBuilder();

    /**
     * @param match the held-out patches (dropped after the last wave)
     * @param quality the target PSNR (dB)
     * @param learned the model (null: the rule renders)
     * @param replayed the chosen family replayed on the match patches ({@link QualityTarget.Choice#family})
     * @param learnedPolicy the model's policy at a cutoff, for the waves that take the model
     */
    QualityAim(QualityMatch match, double quality, LearnedModel learned, DoubleFunction<PolicyFactory> replayed,
               DoubleFunction<PolicyFactory> learnedPolicy, SamplerSettings s) {
        this.match = match;
        this.learned = learned;
        this.replayed = replayed;
        this.learnedPolicy = learnedPolicy;
        this.pixels = match.bucketPixels();
        this.imagePixels = (double) s.imageWidth * s.imageHeight;
        this.budget = 3 * imagePixels * Math.pow(10, -(quality + MARGIN_DB) / 10);
    }

    /** Predicted summed squared error per pixel (RGB summed) of the family at u, from the held-out patches. */
    private double perPixel(QualityMatch.Cost c) {
        double p = 0;
        for (double v : pixels) {
            p += v;
        }
        return p > 0 ? c.squaredError() / p : 0;
    }

    @Override
    public WavePolicy policy(int wave, QualityProbes.Totals soFar, SamplerSettings s) {
        long rendered = soFar.points();
        double pixelsLeft = imagePixels - rendered;
        predictedDone += lastPerPixel * (rendered - pixelsDone);
        pixelsDone = rendered;
        double measured = soFar.meanError() * rendered;
        double ratio = wave == familyWave || predictedDone <= 0 ? 1 : (measured - measuredBase) / predictedDone;
        if (learned != null && ratio > SWITCH_RATIO) {
            // The patches misjudge the model here: the rule's family from now on, its ratio measured afresh.
            log.append(String.format(Locale.ROOT, "%swave %d: the model measured %.3g times its"
                + " prediction, so the rule", wave == 0 ? "" : "; ", wave + 1, ratio));
            learned = null;
            replayed = QualityTarget.ruleFamily();
            measuredBase = measured;
            predictedDone = 0;
            familyWave = wave;
            ratio = 1;
        }
        final double r = ratio;
        // A wave compensates for the error of those before it, but never aims below a quarter of the
        // image's mean allowance: the waves' measurements are noisy, and full depth is dear.
        double floor = budget / (4 * imagePixels);
        double allowed = pixelsLeft > 0 ? Math.max(floor, (budget - measured) / pixelsLeft) : floor;
        WavePolicy chosen;
        QualityMatch.Search found = match.search(replayed, c -> r * perPixel(c) <= allowed, s);
        cheapest &= found.reached() && found.at() == 1;
        if (!found.reached()) {
            lastPerPixel = 0;
            chosen = WavePolicy.full();
            log.append(String.format(Locale.ROOT, "%swave %d: full depth (ratio %.3g)",
                log.length() == 0 ? "" : "; ", wave + 1, ratio));
        } else {
            lastPerPixel = perPixel(found.cost());
            double setting = learned != null ? learned.cutoffAt(found.at()) : QualityTarget.ruleScaleAt(found.at());
            chosen = learned != null ? WavePolicy.learned(setting, learnedPolicy.apply(setting))
                : WavePolicy.rule(setting);
            log.append(String.format(Locale.ROOT, "%swave %d: %s %.4g (ratio %.3g)",
                log.length() == 0 ? "" : "; ", wave + 1, learned != null ? "cutoff" : "contrast x", setting, ratio));
        }
        if (wave == WaveControl.WAVES.length - 1) {
            match.clear();
        }
        return chosen;
    }

    /** What the waves chose so far, in order. */
    String log() {
        return log.toString();
    }

    /** Whether every wave so far took its family's cheapest setting. */
    boolean cheapest() {
        return cheapest;
    }
}
