package org.lass.learning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * How many patches the match's aim asks for ({@link PatchAim#patches(double, int,
 * double, double)}): the count where the bound's cost, falling as one over the root of the
 * held-out patches, and the patches' own cost beyond the rule add up to least.
 */
class AimPatchesTest {
    /** The two costs, as shares of the rule's render, at n held-out patches. */
    private static double cost(double share, int heldOut, double costPerPatch, double imageSamples, double n) {
        return share * Math.sqrt(heldOut / n) + 2 * n * costPerPatch / imageSamples;
    }

    @ParameterizedTest(name = "share {0} at {1} held out, {2} samples a patch, {3} the image")
    @CsvSource({"0.05, 16, 1118, 3.2e6", "0.05, 16, 751, 1.81e7", "0.2, 48, 900, 1e6", "0.01, 8, 600, 5e7"})
    void theCountIsWhereTheTwoCostsAreLeast(double share, int heldOut, double costPerPatch, double imageSamples) {
        int patches = PatchAim.patches(share, heldOut, costPerPatch, imageSamples);
        assertEquals(0, patches % 2, "a training patch for every held-out one");
        double at = cost(share, heldOut, costPerPatch, imageSamples, patches / 2.0);
        // Rounded up to whole patches: within 1% of the least, and 20% fewer or more cost more.
        for (double n = 1; n < 1e5; n *= 1.01) {
            assertTrue(at <= cost(share, heldOut, costPerPatch, imageSamples, n) * 1.01, patches + " against " + n);
        }
        assertTrue(cost(share, heldOut, costPerPatch, imageSamples, 0.8 * patches / 2) > at);
        assertTrue(cost(share, heldOut, costPerPatch, imageSamples, 1.2 * patches / 2) > at);
    }

    @Test
    void patchesFourTimesCheaperOfTheRenderBuyTwoAndAHalfTimesAsMany() {
        int base = PatchAim.patches(0.05, 16, 1000, 4e7);
        int cheaper = PatchAim.patches(0.05, 16, 1000, 16e7);
        // (A / 2c)^(2/3): a quarter of the cost, 4^(2/3) = 2.52 times the patches (within the rounding to pairs).
        assertEquals(Math.pow(4, 2.0 / 3), cheaper / (double) base, 0.01);
        // The same bound's cost measured on more held-out patches says the spread is wider per patch: more patches.
        assertTrue(PatchAim.patches(0.05, 64, 1000, 4e7) > base);
    }

    @Test
    void withoutAFigureItAsksForNone() {
        assertEquals(0, PatchAim.patches(0, 16, 1000, 4e6), "the bound cost nothing");
        assertEquals(0, PatchAim.patches(Double.NaN, 16, 1000, 4e6));
        assertEquals(0, PatchAim.patches(0.05, 0, 1000, 4e6), "no held-out patch");
        assertEquals(0, PatchAim.patches(0.05, 16, 0, 4e6), "patches free beyond the rule");
        assertEquals(0, PatchAim.patches(0.05, 16, 1000, 0), "no samples of the rule's");
    }
}
