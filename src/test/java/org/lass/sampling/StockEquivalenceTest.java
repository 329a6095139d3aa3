package org.lass.sampling;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** lass's sampler with the full and contrast policies against Sunflow's own bucket sampler. */
class StockEquivalenceTest {
    @BeforeAll
    static void registerSampler() {
        LassSampler.register();
    }

    @ParameterizedTest(name = "{0} aa {1} {2} vs stock aa {3} {4}, {5}, jitter={6}, threads={7}, {8}x{9}")
    @CsvSource({
        "full,     2,  2, 2, 2, box,      false, 1, 45, 37",
        "full,     0,  2, 2, 2, gaussian, false, 2, 45, 37",
        "full,     0,  2, 2, 2, mitchell, true,  2, 40, 33",
        "contrast, 0,  2, 0, 2, gaussian, false, 1, 45, 37",
        "contrast, 0,  2, 0, 2, triangle, true,  2, 50, 20",
        "contrast, -1, 1, -1, 1, box,     false, 2, 33, 35",
        "contrast, 1,  3, 1, 3, gaussian, false, 2, 20, 18",
    })
    void equalsStock(String policy, int min, int max, int stockMin, int stockMax, String filter, boolean jitter,
                     int threads, int width, int height) {
        TestScenes.Capture stock = TestScenes.render(TestScenes.spheres(width, height), "bucket", stockMin, stockMax,
            filter, jitter, threads);
        TestScenes.Capture lass = TestScenes.render(TestScenes.spheres(width, height), "lass", min, max, filter,
            jitter, threads, "lass.policy", policy);
        assertArrayEquals(stock.rgb, lass.rgb, "float RGB buffers differ");
        assertArrayEquals(stock.alpha, lass.alpha, "alpha buffers differ");
        int differing = 0;
        for (int p = 0; p < width * height; p++) {
            if (stock.rgba8(p) != lass.rgba8(p)) {
                differing++;
            }
        }
        assertEquals(0, differing, "8-bit pixels differ");
        assertTrue(nonBlack(stock) > width * height / 4, "scene should cover the image");
    }

    private static int nonBlack(TestScenes.Capture c) {
        int n = 0;
        for (int p = 0; p < c.width * c.height; p++) {
            if (c.rgb[3 * p] + c.rgb[3 * p + 1] + c.rgb[3 * p + 2] > 0.01f) {
                n++;
            }
        }
        return n;
    }
}
