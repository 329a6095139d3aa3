package org.lass.learning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.lass.sampling.Patch;
import org.lass.sampling.SamplerSettings;
import org.sunflow.core.Options;

/**
 * The lattice that spreads a learning's patches: its stride is the one whose lattice has the
 * longest shortest vector, found without trying every vector, so that a few patches of a very
 * large image are chosen at once.
 */
class LearnBucketsTest {
    /** The definition: every vector (dx, dy) with |dx| <= N, 0 <= dy <= N of the lattice x + s*y = 0 mod N. */
    private static int strideByEveryVector(int period) {
        if (period <= 2) {
            return 1;
        }
        int best = 1;
        long bestLength = -1;
        for (int s = 1; s < period; s++) {
            long shortest = Long.MAX_VALUE;
            for (int dy = 0; dy <= period; dy++) {
                for (int dx = -period; dx <= period; dx++) {
                    if ((dx != 0 || dy != 0) && Math.floorMod(dx + (long) s * dy, period) == 0) {
                        shortest = Math.min(shortest, (long) dx * dx + (long) dy * dy);
                    }
                }
            }
            if (shortest > bestLength) {
                bestLength = shortest;
                best = s;
            }
        }
        return best;
    }

    @Test
    void theStrideIsTheOneWithTheLongestShortestVector() {
        for (int period = 1; period <= 160; period++) {
            assertEquals(strideByEveryVector(period), LearnBuckets.stride(period), "period " + period);
        }
    }

    /** 16384 x 16384 pixels hold a million cells: 96 patches are a lattice of period about 11,000. */
    @Test
    @Timeout(value = 120, unit = TimeUnit.SECONDS, threadMode = Timeout.ThreadMode.SEPARATE_THREAD)
    void aFewPatchesOfAVeryLargeImageAreChosen() {
        Options options = new Options();
        options.addInteger("aa.min", 0);
        options.addInteger("aa.max", 2);
        options.addString("filter", "gaussian");
        SamplerSettings s = new SamplerSettings(options, 16384, 16384);
        List<Patch> patches = LearnPatches.choose(s, LearnPatches.MAX_PATCHES);
        assertTrue(Math.abs(patches.size() - LearnPatches.MAX_PATCHES) <= 0.15 * LearnPatches.MAX_PATCHES,
            patches.size() + " patches");
        // Spread: they reach every quarter of the image.
        boolean[] quarters = new boolean[4];
        for (Patch p : patches) {
            quarters[(p.geometry().x0() < 8192 ? 0 : 1) + (p.geometry().y0() < 8192 ? 0 : 2)] = true;
        }
        for (boolean q : quarters) {
            assertTrue(q, "a quarter without a patch");
        }
    }
}
