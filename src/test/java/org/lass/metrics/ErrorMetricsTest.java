package org.lass.metrics;

import org.lass.image.ImageBuffer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.lass.grid.DisplayColour;

class ErrorMetricsTest {

    private static ImageBuffer randomLinear(int width, int height, long seed) {
        Random random = new Random(seed);
        ImageBuffer image = ImageBuffer.linear(width, height);
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                image.setRgb(x, y, random.nextFloat() * 1.5f, random.nextFloat(), random.nextFloat());
            }
        }
        return image;
    }

    private static ImageBuffer copy(ImageBuffer source) {
        ImageBuffer copy = ImageBuffer.linear(source.width(), source.height());
        for (int y = 0; y < source.height(); y++) {
            for (int x = 0; x < source.width(); x++) {
                copy.setRgb(x, y, source.rgb(x, y, 0), source.rgb(x, y, 1), source.rgb(x, y, 2));
            }
        }
        return copy;
    }

    @Test
    void identicalImagesHaveNoError() {
        ImageBuffer image = randomLinear(32, 24, 7);
        ErrorReport report = ErrorMetrics.compare(image, copy(image));
        assertEquals(0.0, report.rmse());
        assertEquals(Double.POSITIVE_INFINITY, report.psnr());
        assertEquals(0.0, report.maxPixelError());
        assertEquals(0, report.visibleErrorPixels());
        assertEquals(32 * 24, report.pixels());
        assertEquals(0, report.nonFinitePixels());
        assertEquals("inf", report.psnrText());
        assertTrue(report.format().contains("inf dB"), report.format());
    }

    @Test
    void onePixelDifferenceGivesHandComputedFigures() {
        ImageBuffer test = ImageBuffer.displayReferred(2, 2);
        ImageBuffer reference = ImageBuffer.displayReferred(2, 2);
        test.setRgb(1, 0, 0.5f, 0.25f, 0f);
        ErrorReport report = ErrorMetrics.compare(test, reference);
        // Squared errors 0.25 + 0.0625 = 0.3125 over 4 pixels x 3 channels.
        assertEquals(0.1613743060919757, report.rmse(), 1e-12);
        assertEquals(15.84331224367531, report.psnr(), 1e-9);
        assertEquals(0.75, report.maxPixelError(), 1e-12);
        assertEquals(1, report.visibleErrorPixels());
        assertEquals(4, report.pixels());
    }

    @Test
    void errorBelowThresholdIsNotVisible() {
        ImageBuffer test = ImageBuffer.displayReferred(2, 2);
        ImageBuffer reference = ImageBuffer.displayReferred(2, 2);
        test.setRgb(1, 0, 0.5f, 0.25f, 0f);
        // Summed error 3 x 0.03125 = 0.09375 < 0.1.
        reference.setRgb(0, 1, 0.03125f, 0.03125f, 0.03125f);
        ErrorReport report = ErrorMetrics.compare(test, reference);
        assertEquals(1, report.visibleErrorPixels());
        assertEquals(0.75, report.maxPixelError(), 1e-12);
        assertEquals(0.1621289835028477, report.rmse(), 1e-12);
        assertEquals(15.80278680356334, report.psnr(), 1e-9);
    }

    @Test
    void comparisonIsSymmetric() {
        ImageBuffer a = randomLinear(16, 8, 1);
        ImageBuffer b = randomLinear(16, 8, 2);
        ErrorReport ab = ErrorMetrics.compare(a, b);
        assertEquals(ab, ErrorMetrics.compare(b, a));
        assertTrue(ab.rmse() > 0);
    }

    @Test
    void sizeMismatchNamesBothSizes() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ErrorMetrics.compare(ImageBuffer.linear(3, 2), ImageBuffer.linear(2, 3)));
        assertTrue(e.getMessage().contains("3x2"), e.getMessage());
        assertTrue(e.getMessage().contains("2x3"), e.getMessage());
        assertThrows(IllegalArgumentException.class,
                () -> ErrorMetrics.perPixelError(ImageBuffer.linear(3, 2), ImageBuffer.linear(3, 3)));
    }

    @Test
    void nonFinitePixelsAreCountedAndMappedNeverNaN() {
        ImageBuffer test = ImageBuffer.linear(2, 2);
        ImageBuffer reference = ImageBuffer.linear(2, 2);
        test.setRgb(0, 0, Float.NaN, Float.NaN, Float.NaN);               // maps to 0
        test.setRgb(1, 0, Float.POSITIVE_INFINITY, 0f, 0f);               // maps to (1, 0, 0)
        reference.setRgb(0, 1, Float.NEGATIVE_INFINITY, 0f, Float.NaN);   // maps to 0
        ErrorReport report = ErrorMetrics.compare(test, reference);
        assertEquals(3, report.nonFinitePixels());
        assertEquals(Math.sqrt(1.0 / 12), report.rmse(), 1e-12);
        assertEquals(10.79181246047625, report.psnr(), 1e-9);
        assertEquals(1.0, report.maxPixelError(), 1e-12);
        assertEquals(1, report.visibleErrorPixels());
        assertFalse(report.format().contains("NaN"), report.format());
        for (float e : ErrorMetrics.perPixelError(test, reference)) {
            assertTrue(Float.isFinite(e));
        }
    }

    @Test
    void linearBufferComparesThroughTheDisplayTransform() {
        ImageBuffer linear = randomLinear(8, 4, 3);
        ImageBuffer display = ImageBuffer.displayReferred(8, 4);
        for (int y = 0; y < 4; y++) {
            for (int x = 0; x < 8; x++) {
                display.setRgb(x, y, DisplayColour.encode(linear.rgb(x, y, 0)),
                        DisplayColour.encode(linear.rgb(x, y, 1)),
                        DisplayColour.encode(linear.rgb(x, y, 2)));
            }
        }
        assertEquals(0.0, ErrorMetrics.compare(linear, display).rmse());
        // Linear 0.25 is not display 0.25: the transform is really applied.
        ImageBuffer quarterLinear = ImageBuffer.linear(1, 1);
        ImageBuffer quarterDisplay = ImageBuffer.displayReferred(1, 1);
        quarterLinear.setRgb(0, 0, 0.25f, 0.25f, 0.25f);
        quarterDisplay.setRgb(0, 0, 0.25f, 0.25f, 0.25f);
        assertTrue(ErrorMetrics.compare(quarterLinear, quarterDisplay).rmse() > 0.1);
    }

    @Test
    void perPixelErrorIsSummedAbsoluteDifference() {
        ImageBuffer test = ImageBuffer.displayReferred(2, 1);
        ImageBuffer reference = ImageBuffer.displayReferred(2, 1);
        test.setRgb(0, 0, 0.5f, 0f, 0.25f);
        reference.setRgb(0, 0, 0f, 0.5f, 0f);
        reference.setRgb(1, 0, 1f, 1f, 1f);
        float[] error = ErrorMetrics.perPixelError(test, reference);
        assertEquals(1.25f, error[0], 1e-6f);
        assertEquals(3f, error[1], 1e-6f);
    }

    @Test
    void formatIsOneAlignedBlock() {
        ErrorReport report = ErrorMetrics.compare(randomLinear(4, 4, 5), randomLinear(4, 4, 6));
        String[] lines = report.format().split(System.lineSeparator());
        assertEquals(5, lines.length);
        int valueColumn = -1;
        for (String line : lines) {
            int column = firstValueColumn(line);
            if (valueColumn < 0) {
                valueColumn = column;
            }
            assertEquals(valueColumn, column, "misaligned: " + line);
        }
        assertTrue(report.format().contains(String.format(java.util.Locale.ROOT, "%.2f", report.psnr())));
    }

    /** The column where the value starts: after the name and at least two spaces. */
    private static int firstValueColumn(String line) {
        int column = line.indexOf("  ");
        assertTrue(column > 0, "no gap after the name: " + line);
        while (line.charAt(column) == ' ') {
            column++;
        }
        return column;
    }
}
