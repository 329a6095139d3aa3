package org.lass.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

/** The yardstick's interpolation: the rule's front, the bracket of a PSNR, log-linear costs in it. */
class EqualPsnrTest {
    private static final EqualPsnr.Point LOOSE = new EqualPsnr.Point(0.2f, 40, 4);
    private static final EqualPsnr.Point DEFAULT = new EqualPsnr.Point(0.1f, 42, 8);
    private static final EqualPsnr.Point TIGHT = new EqualPsnr.Point(0.05f, 44, 16);
    /** More samples than DEFAULT for less PSNR: dominated, as the rule at samples > 1 can be. */
    private static final EqualPsnr.Point DOMINATED = new EqualPsnr.Point(0.07f, 41, 10);
    private static final List<EqualPsnr.Point> SWEEP = List.of(TIGHT, DOMINATED, LOOSE, DEFAULT);

    @Test
    void theFrontLeavesOutDominatedPointsAndRisesInPsnr() {
        assertEquals(List.of(LOOSE, DEFAULT, TIGHT), EqualPsnr.front(SWEEP));
    }

    @Test
    void samplesAreInterpolatedInLogAgainstPsnr() {
        EqualPsnr.Bracket at43 = EqualPsnr.at(SWEEP, 43).orElseThrow();
        assertEquals(DEFAULT, at43.low());
        assertEquals(TIGHT, at43.high());
        assertEquals(0.5, at43.fraction(), 1e-12);
        // Halfway in PSNR between 8 and 16 samples is their geometric mean, not 12.
        assertEquals(Math.sqrt(8 * 16), at43.samplesPerPixel(), 1e-9);
        assertEquals("0.1-0.05", at43.contrasts());
        // Any cost measured at the two ends, e.g. their wall times, the same way.
        assertEquals(Math.sqrt(2.0 * 8.0), at43.interpolate(2, 8), 1e-9);
    }

    @Test
    void aDominatedPointNeverBracketsAPsnr() {
        // 41 dB lies between LOOSE and DEFAULT on the front; DOMINATED (41 dB at 10 spp) is not used.
        EqualPsnr.Bracket at41 = EqualPsnr.at(SWEEP, 41).orElseThrow();
        assertEquals(LOOSE, at41.low());
        assertEquals(DEFAULT, at41.high());
        assertEquals(Math.sqrt(4 * 8), at41.samplesPerPixel(), 1e-9);
    }

    @Test
    void aPsnrOnAFrontPointIsThatPointsCost() {
        assertEquals(8, EqualPsnr.at(SWEEP, 42).orElseThrow().samplesPerPixel(), 1e-9);
        assertEquals(4, EqualPsnr.at(SWEEP, 40).orElseThrow().samplesPerPixel(), 1e-9);
        assertEquals(16, EqualPsnr.at(SWEEP, 44).orElseThrow().samplesPerPixel(), 1e-9);
    }

    @Test
    void aPsnrOutsideTheSweepIsNotExtrapolated() {
        assertTrue(EqualPsnr.at(SWEEP, 39.99).isEmpty());
        assertTrue(EqualPsnr.at(SWEEP, 44.01).isEmpty());
        assertTrue(EqualPsnr.at(SWEEP, Double.NaN).isEmpty());
        assertTrue(EqualPsnr.at(List.of(DEFAULT), 43).isEmpty());
    }

    @Test
    void costsMustBePositiveToInterpolateInLog() {
        EqualPsnr.Bracket b = EqualPsnr.at(SWEEP, 43).orElseThrow();
        assertThrows(IllegalArgumentException.class, () -> b.interpolate(0, 1));
        assertThrows(IllegalArgumentException.class, () -> new EqualPsnr.Bracket(DEFAULT, TIGHT, 1.5));
    }
}
