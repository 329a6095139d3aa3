package org.lass.image;

import org.lass.metrics.ErrorMetrics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import org.junit.jupiter.api.Test;
import org.lass.grid.DisplayColour;

class ImageBufferTest {

    @Test
    void linearValuesAreReadThroughDisplayColour() {
        ImageBuffer image = ImageBuffer.linear(3, 2);
        image.setRgb(2, 1, 0.2f, 4f, -1f);
        assertTrue(image.isLinear());
        assertEquals(DisplayColour.encode(0.2f), image.displayRgb(2, 1, 0));
        assertEquals(1f, image.displayRgb(2, 1, 1));
        assertEquals(0f, image.displayRgb(2, 1, 2));
        assertEquals(0.2f, image.rgb(2, 1, 0));
    }

    @Test
    void displayReferredValuesAreOnlyClamped() {
        ImageBuffer image = ImageBuffer.displayReferred(1, 1);
        image.setRgb(0, 0, 0.25f, 1.5f, Float.NaN);
        assertFalse(image.isLinear());
        assertEquals(0.25f, image.displayRgb(0, 0, 0));
        assertEquals(1f, image.displayRgb(0, 0, 1));
        assertEquals(0f, image.displayRgb(0, 0, 2));
    }

    @Test
    void nonFinitePixelsAreCounted() {
        ImageBuffer image = ImageBuffer.linear(4, 1);
        image.setRgb(0, 0, Float.NaN, 0f, 0f);
        image.setRgb(1, 0, 0f, Float.POSITIVE_INFINITY, Float.NEGATIVE_INFINITY);
        image.setRgb(2, 0, 1e30f, 0f, 0f);
        assertEquals(2, image.nonFinitePixelCount());
        assertFalse(image.isFinite(0, 0));
        assertTrue(image.isFinite(2, 0));
        for (float v : image.displayPixels()) {
            assertTrue(v >= 0f && v <= 1f, "display value " + v);
        }
    }

    @Test
    void eightBitRoundTripIsExact() {
        ImageBuffer image = ImageBuffer.displayReferred(16, 16);
        for (int y = 0; y < 16; y++) {
            for (int x = 0; x < 16; x++) {
                int v = y * 16 + x;
                image.setRgb(x, y, v / 255f, (255 - v) / 255f, (v * 7 % 256) / 255f);
            }
        }
        BufferedImage display = image.toDisplayImage();
        assertEquals(0x00ff00, display.getRGB(0, 0) & 0xffffff);
        assertEquals(255, (display.getRGB(15, 15) >> 16) & 0xff);
        ImageBuffer back = ImageBuffer.fromDisplayImage(display);
        assertEquals(0.0, ErrorMetrics.compare(image, back).rmse());
        assertFalse(back.hasAlpha());
    }

    @Test
    void roundsAsSunflowDoes() {
        ImageBuffer image = ImageBuffer.displayReferred(2, 1);
        image.setRgb(0, 0, 0.5f / 255f, 1.49f / 255f, 1.51f / 255f);
        image.setRgb(1, 0, 254.5f / 255f, 1f, 0f);
        BufferedImage display = image.toDisplayImage();
        assertEquals(0x010102, display.getRGB(0, 0) & 0xffffff);
        assertEquals(0xffff00, display.getRGB(1, 0) & 0xffffff);
    }

    @Test
    void alphaIsKept() {
        ImageBuffer image = ImageBuffer.linear(2, 1);
        image.setAlpha(1, 0, 0f);
        assertEquals(1f, image.alpha(0, 0));
        BufferedImage display = image.toDisplayImage();
        assertEquals(255, display.getRGB(0, 0) >>> 24);
        assertEquals(0, display.getRGB(1, 0) >>> 24);
        ImageBuffer back = ImageBuffer.fromDisplayImage(display);
        assertTrue(back.hasAlpha());
        assertEquals(0f, back.alpha(1, 0));
        assertThrows(IllegalStateException.class,
                () -> ImageBuffer.displayReferred(1, 1).setAlpha(0, 0, 1f));
    }

    @Test
    void badSizesAndIndicesAreRejected() {
        assertThrows(IllegalArgumentException.class, () -> ImageBuffer.linear(0, 5));
        assertThrows(IllegalArgumentException.class, () -> ImageBuffer.displayReferred(4, -1));
        ImageBuffer image = ImageBuffer.linear(4, 3);
        IndexOutOfBoundsException e = assertThrows(IndexOutOfBoundsException.class,
                () -> image.setRgb(4, 0, 0f, 0f, 0f));
        assertTrue(e.getMessage().contains("4x3"), e.getMessage());
        assertThrows(IndexOutOfBoundsException.class, () -> image.displayRgb(0, 0, 3));
    }
}
