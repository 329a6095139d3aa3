package org.lass.learning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.lass.sampling.QualityProbes;
import org.lass.sampling.SamplerSettings;
import org.lass.sampling.WavePolicy;
import org.sunflow.core.Options;

/**
 * The waves' aim where the held-out patches predict no error at all (they missed every feature the
 * image's own probes find): no ratio corrects a prediction of none, so the rule's waves aim by what
 * they measured.
 */
class WaveAllowanceTest {
    private static final int W = 64;
    private static final int H = 64;
    private static final double PIXELS = W * H;
    private static final double TARGET = 40;
    /** The image's summed squared error (RGB summed) at the target and the aim's margin. */
    private static final double BUDGET = 3 * PIXELS * Math.pow(10, -(TARGET + QualityAim.MARGIN_DB) / 10);

    private static SamplerSettings settings() {
        Options options = new Options();
        options.addInteger("aa.min", 0);
        options.addInteger("aa.max", 2);
        return new SamplerSettings(options, W, H);
    }

    /** Patches that saw no error: every setting of every family predicts none. */
    private static QualityMatch blind() {
        return new QualityMatch(1, 1, 1);
    }

    private static QualityProbes.Totals totals(long points, double summedError) {
        return new QualityProbes.Totals(points / 256, points, points / 10, points, points == 0 ? 0 : summedError / points, 0);
    }

    @Test
    void theMeasuredLawCarriesAWavesErrorToOtherScalesCautiously() {
        SamplerSettings s = settings();
        WaveAllowance waves = new WaveAllowance(blind(), TARGET, s);
        WavePolicy first = waves.choose(0, 1, 0, QualityTarget.ruleFamily(), null, null, s);
        assertEquals(WavePolicy.Kind.RULE, first.kind());
        assertEquals(8, first.setting(), 1e-12, "blind patches send the first wave to the rule's coarsest scale");
        assertEquals(0, waves.measuredLaw(8), "nothing measured yet");
        waves.advance(totals(512, 512 * 0.01));
        assertEquals(0.01, waves.measuredLaw(8), 1e-12, "at its own scale, what the wave measured");
        assertEquals(0.01 * 2 / 8, waves.measuredLaw(2), 1e-12, "refining: as the scale");
        assertEquals(0.01 * 4, waves.measuredLaw(16), 1e-12, "coarsening: as the scale squared");
    }

    @Test
    void errorWherePatchesPredictedNoneAimsByTheWavesOwnProbes() {
        SamplerSettings s = settings();
        QualityAim aim = new QualityAim(blind(), TARGET, null, QualityTarget.ruleFamily(), null, s);
        WavePolicy first = aim.policy(0, totals(0, 0), s);
        assertEquals(8, first.setting(), 1e-12);
        // The first wave's eighth of the image measured 4 times the image's mean allowance per pixel.
        double perPixel = 4 * BUDGET / PIXELS;
        WavePolicy second = aim.policy(1, totals(512, 512 * perPixel), s);
        assertEquals(WavePolicy.Kind.RULE, second.kind(), aim.log());
        assertTrue(second.setting() < 8, "the second wave refines: " + aim.log());
        double allowed = (BUDGET - 512 * perPixel) / (PIXELS - 512);
        assertTrue(perPixel * second.setting() / 8 <= allowed * (1 + 1e-9), "within what is left: " + aim.log());
        // Twice the scale would not have been.
        assertTrue(perPixel * Math.min(8, 2 * second.setting()) / 8 > allowed, aim.log());
        assertTrue(aim.log().contains("aimed by the waves' probes"), aim.log());
    }

    @Test
    void errorBeyondEveryScaleOfTheRuleGoesToFullDepth() {
        SamplerSettings s = settings();
        QualityAim aim = new QualityAim(blind(), TARGET, null, QualityTarget.ruleFamily(), null, s);
        aim.policy(0, totals(0, 0), s);
        // So much error at scale 8 that even 2^-6 of it, as the scale, leaves more than the whole allowance.
        WavePolicy second = aim.policy(1, totals(512, BUDGET * 8 * 64 * 8), s);
        assertEquals(WavePolicy.Kind.FULL, second.kind(), aim.log());
    }
}
