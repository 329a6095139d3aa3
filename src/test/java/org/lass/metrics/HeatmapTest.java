package org.lass.metrics;

import org.lass.image.ImageBuffer;
import org.lass.image.ImageIo;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class HeatmapTest {
    private static final String SAMPLES = "primary samples / pixel";

    /** Sample counts 1..16 spread over a width x height grid. */
    private static int[] sampleCounts(int width, int height) {
        int[] counts = new int[width * height];
        for (int i = 0; i < counts.length; i++) {
            counts[i] = 1 + (i * 7) % 16;
        }
        return counts;
    }

    private static double luminance(int rgb) {
        return 0.2126 * ((rgb >> 16) & 0xff) + 0.7152 * ((rgb >> 8) & 0xff) + 0.0722 * (rgb & 0xff);
    }

    @Test
    void autoRangeIsTheDataRange() {
        float[] errors = {0.3f, 0.05f, 2.2f, 1.0f, 0.7f, 0.1f};
        Heatmap map = Heatmap.of(errors, 3, 2, "summed |RGB error| / pixel");
        assertEquals(0.05f, map.rangeMin());
        assertEquals(2.2f, map.rangeMax());
        assertFalse(map.isFixedRange());
        List<Double> ticks = map.tickValues();
        assertEquals(map.rangeMin(), ticks.get(0));
        assertEquals(map.rangeMax(), ticks.get(ticks.size() - 1));
        assertTrue(ticks.size() >= 3, "intermediate ticks expected: " + ticks);
        for (int i = 1; i < ticks.size(); i++) {
            assertTrue(ticks.get(i) > ticks.get(i - 1), "ticks not increasing: " + ticks);
        }
    }

    @Test
    void fixedRangeIsUsedAndClampsOutliers() {
        float[] values = {-5f, 0.5f, 9f, 2f};
        Heatmap map = Heatmap.of(values, 2, 2, "error").withRange(0, 4);
        assertEquals(0.0, map.rangeMin());
        assertEquals(4.0, map.rangeMax());
        assertTrue(map.isFixedRange());
        assertEquals(List.of(0.0, 1.0, 2.0, 3.0, 4.0), map.tickValues());
        BufferedImage image = map.render();
        assertEquals(Heatmap.rampRgb(0), image.getRGB(0, 0) & 0xffffff);
        assertEquals(Heatmap.rampRgb(1), image.getRGB(0, 1) & 0xffffff);
        assertEquals(Heatmap.rampRgb(0.5), image.getRGB(1, 1) & 0xffffff);
        assertThrows(IllegalArgumentException.class, () -> map.withRange(2, 1));
        assertThrows(IllegalArgumentException.class, () -> map.withRange(0, Double.NaN));
        Heatmap auto = map.withAutoRange();
        assertEquals(-5.0, auto.rangeMin());
        assertEquals(9.0, auto.rangeMax());
    }

    @Test
    void rampColoursGetSteadilyBrighter() {
        double previous = -1;
        for (int i = 0; i <= 255; i++) {
            double l = luminance(Heatmap.rampRgb(i / 255.0));
            assertTrue(l >= previous, "luminance falls at " + i);
            previous = l;
        }
        for (int i = 1; i <= 10; i++) {
            assertTrue(luminance(Heatmap.rampRgb(i / 10.0)) > luminance(Heatmap.rampRgb((i - 1) / 10.0)));
        }
        assertEquals(Heatmap.rampRgb(0), Heatmap.rampRgb(-3));
        assertEquals(Heatmap.rampRgb(1), Heatmap.rampRgb(7));
    }

    @Test
    void extremesGetTheEndColours() {
        int[] counts = sampleCounts(20, 10);
        Heatmap map = Heatmap.of(counts, 20, 10, SAMPLES);
        BufferedImage image = map.render();
        int maxIndex = -1;
        int minIndex = -1;
        for (int i = 0; i < counts.length; i++) {
            if (counts[i] == 16) {
                maxIndex = i;
            }
            if (counts[i] == 1) {
                minIndex = i;
            }
        }
        assertEquals(Heatmap.rampRgb(1), image.getRGB(maxIndex % 20, maxIndex / 20) & 0xffffff);
        assertEquals(Heatmap.rampRgb(0), image.getRGB(minIndex % 20, minIndex / 20) & 0xffffff);
        // The colour bar runs from the minimum's colour to the maximum's.
        int row = map.barMiddleRow();
        assertEquals(Heatmap.rampRgb(0), image.getRGB(map.barLeft(), row) & 0xffffff);
        assertEquals(Heatmap.rampRgb(1), image.getRGB(map.barRight(), row) & 0xffffff);
    }

    @Test
    void imageIsDataPlusLegend() {
        Heatmap wide = Heatmap.of(sampleCounts(400, 30), 400, 30, SAMPLES);
        BufferedImage image = wide.render();
        assertEquals(400, image.getWidth());
        assertEquals(30 + Heatmap.LEGEND_HEIGHT, image.getHeight());

        Heatmap small = Heatmap.of(sampleCounts(32, 24), 32, 24, SAMPLES);
        assertEquals(Heatmap.MIN_LEGEND_WIDTH, small.render().getWidth());
        assertEquals(24 + Heatmap.LEGEND_HEIGHT, small.render().getHeight());

        Heatmap scaled = small.withScale(12);
        BufferedImage big = scaled.render();
        assertEquals(32 * 12, big.getWidth());
        assertEquals(24 * 12 + Heatmap.LEGEND_HEIGHT, big.getHeight());
        assertEquals(scaled.imageWidth(), big.getWidth());
        assertEquals(scaled.imageHeight(), big.getHeight());
        // Each value fills its 12 x 12 block.
        assertEquals(big.getRGB(12, 0), big.getRGB(23, 11));
        assertThrows(IllegalArgumentException.class, () -> small.withScale(0));
    }

    @Test
    void discreteTicksAreIntegers() {
        Heatmap map = Heatmap.of(sampleCounts(20, 10), 20, 10, SAMPLES);
        assertTrue(map.isDiscrete());
        assertEquals(1.0, map.rangeMin());
        assertEquals(16.0, map.rangeMax());
        for (double tick : map.tickValues()) {
            assertEquals(Math.rint(tick), tick, "non-integer tick");
            assertFalse(map.tickLabel(tick).contains("."), map.tickLabel(tick));
        }
        // A narrow integer range still labels integers only.
        Heatmap narrow = Heatmap.of(new int[] {1, 2, 2, 3}, 2, 2, SAMPLES);
        assertEquals(List.of(1.0, 2.0, 3.0), narrow.tickValues());
        // Continuous maps label decimals.
        assertTrue(map.withDiscrete(false).withRange(0, 0.5).tickLabel(0.25).contains("."));
    }

    @Test
    void legendShowsTextInTitleAndLabelRows() {
        Heatmap map = Heatmap.of(sampleCounts(32, 24), 32, 24, SAMPLES);
        BufferedImage image = map.render();
        assertTrue(map.title().startsWith(SAMPLES), map.title());
        int top = 24;
        assertTrue(darkPixels(image, top, top + 19) > 50, "title not drawn");
        assertTrue(darkPixels(image, top + 37, top + Heatmap.LEGEND_HEIGHT) > 20, "labels not drawn");
    }

    private static int darkPixels(BufferedImage image, int fromRow, int toRow) {
        int count = 0;
        for (int y = fromRow; y < toRow; y++) {
            for (int x = 0; x < image.getWidth(); x++) {
                if (luminance(image.getRGB(x, y)) < 128) {
                    count++;
                }
            }
        }
        return count;
    }

    @Test
    void nonFiniteValuesAreGreyAndIgnoredByTheRange() {
        float[] values = {Float.NaN, 1f, 3f, Float.POSITIVE_INFINITY};
        Heatmap map = Heatmap.of(values, 2, 2, "error");
        assertEquals(1.0, map.rangeMin());
        assertEquals(3.0, map.rangeMax());
        BufferedImage image = map.render();
        assertEquals(Heatmap.NON_FINITE_RGB, image.getRGB(0, 0) & 0xffffff);
        assertEquals(Heatmap.NON_FINITE_RGB, image.getRGB(1, 1) & 0xffffff);
        assertTrue(map.title().contains("non-finite"), map.title());
    }

    @Test
    void constantDataUsesTheTopColour() {
        Heatmap map = Heatmap.of(new int[] {4, 4, 4, 4, 4, 4}, 3, 2, SAMPLES);
        assertEquals(4.0, map.rangeMin());
        assertEquals(4.0, map.rangeMax());
        assertEquals(List.of(4.0), map.tickValues());
        assertEquals(Heatmap.rampRgb(1), map.render().getRGB(2, 1) & 0xffffff);
    }

    @Test
    void badInputIsRejected() {
        assertThrows(IllegalArgumentException.class, () -> Heatmap.of(new float[5], 2, 3, "x"));
        assertThrows(IllegalArgumentException.class, () -> Heatmap.of(new int[0], 0, 0, "x"));
        assertThrows(IllegalArgumentException.class, () -> Heatmap.of(new int[4], 2, 2, " "));
    }

    @Test
    void writesPngAtomically(@TempDir Path folder) throws IOException {
        ImageBuffer test = ImageBuffer.displayReferred(32, 24);
        ImageBuffer reference = ImageBuffer.displayReferred(32, 24);
        test.setRgb(3, 4, 1f, 0f, 0f);
        Heatmap map = Heatmap.ofPixelErrors(test, reference).withScale(4);
        assertEquals(1.0, map.rangeMax());
        Path png = folder.resolve("errors.png");
        map.writePng(png);
        BufferedImage read = ImageIo.readImage(png);
        assertEquals(map.imageWidth(), read.getWidth());
        assertEquals(map.imageHeight(), read.getHeight());
        assertEquals(Heatmap.rampRgb(1), read.getRGB(3 * 4, 4 * 4) & 0xffffff);
        try (Stream<Path> files = Files.list(folder)) {
            assertEquals(1, files.count());
        }
    }
}
