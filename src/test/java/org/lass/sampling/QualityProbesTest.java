package org.lass.sampling;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.lass.image.ImageBuffer;
import org.lass.learning.QualityMatchTest;
import org.lass.learning.WaveControl;

/**
 * The probes measure the image's error against full depth as the two images are written (8-bit
 * display colour): with every pixel drawn and all its filled points traced they give that PSNR
 * (the rounding taken in expectation); with a few points a pixel they stay within their interval
 * of it; they never change the image; and the estimate is the mean and normal interval it says.
 */
class QualityProbesTest {
    static ImageBuffer full;
    static ImageBuffer plain;

    @BeforeAll
    static void renders() {
        QualityMatchTest.recordFullDepth();
        full = QualityMatchTest.full;
        plain = QualityMatchTest.render(new RenderSession("contrast", s -> new ContrastPolicy())).toLinearImage();
    }

    private static QualityProbes.Totals probed(QualityProbes probes, ImageBuffer[] image) {
        RenderSession session = new RenderSession("contrast", s -> new ContrastPolicy()).probing(probes);
        image[0] = QualityMatchTest.render(session).toLinearImage();
        return probes.totals();
    }

    @Test
    void everyPointOfEveryPixelGivesTheImagesPsnr() {
        ImageBuffer[] image = new ImageBuffer[1];
        QualityProbes.Totals t = probed(new QualityProbes(1, 0), image);
        double truth = psnr8(plain, full);
        QualityProbes.Estimate e = QualityProbes.estimate(t, 0.9);
        // Every pixel counts; those whose filter weighs no filled point have no error and are not drawn.
        assertEquals((long) QualityMatchTest.W * QualityMatchTest.H, t.points());
        assertTrue(t.drawn() > t.points() / 4 && t.drawn() <= t.points(), t.drawn() + " drawn of " + t.points());
        assertTrue(truth < 60, "the contrast rule should miss something at this size: " + truth);
        // Exact but for the 8-bit rounding, taken in expectation over where its steps fall: 0.3 dB.
        assertEquals(truth, e.psnr(), 0.3, "exact probes: " + e + " against " + truth);
        assertArrayEquals(plain.displayPixels(), image[0].displayPixels(), "probes changed the image");
    }

    @Test
    void aFewPointsAPixelStayWithinTheirInterval() {
        ImageBuffer[] image = new ImageBuffer[1];
        QualityProbes.Totals t = probed(new QualityProbes(0.5, QualityProbes.POINTS), image);
        double truth = psnr8(plain, full);
        QualityProbes.Estimate e = QualityProbes.estimate(t, 0.9);
        assertTrue(e.lowerPsnr() <= truth && truth <= e.upperPsnr(), e + " against " + truth);
        // Drawn pixels are about half of them; traced samples at most POINTS each.
        assertEquals(0.5, t.drawn() / (double) t.points(), 0.05);
        assertTrue(t.traced() <= QualityProbes.POINTS * t.drawn());
        assertArrayEquals(plain.displayPixels(), image[0].displayPixels(), "probes changed the image");
    }

    /** The PSNR of the two images as written and read back: 8 bits a channel, display colour. */
    static double psnr8(ImageBuffer a, ImageBuffer b) {
        float[] x = a.displayPixels();
        float[] y = b.displayPixels();
        double sum = 0;
        for (int i = 0; i < x.length; i++) {
            double d = ((int) (x[i] * 255 + 0.5f) - (int) (y[i] * 255 + 0.5f)) / 255.0;
            sum += d * d;
        }
        return 10 * Math.log10(x.length / sum);
    }

    @Test
    void theEstimateIsAMeanWithItsNormalInterval() {
        QualityProbes.Totals t = new QualityProbes.Totals(4, 1000, 100, 150, 3e-4, 1e-4);
        QualityProbes.Estimate e = QualityProbes.estimate(t, 0.9);
        assertEquals(10 * Math.log10(3 / 3e-4), e.psnr(), 1e-9);
        double z = 1.2815516;
        assertEquals(10 * Math.log10(3 / (3e-4 + z * 1e-4)), e.lowerPsnr(), 1e-5);
        assertEquals(10 * Math.log10(3 / (3e-4 - z * 1e-4)), e.upperPsnr(), 1e-5);
        assertEquals(0.975, QualityProbes.normalCdf(1.959964), 1e-6);
        assertEquals(1 - QualityProbes.normalCdf(0.7), QualityProbes.normalCdf(-0.7), 1e-12);
        // No error seen: infinite, and the upper end of an interval reaching zero error too.
        QualityProbes.Estimate none = QualityProbes.estimate(new QualityProbes.Totals(1, 10, 10, 0, 0, 0), 0.9);
        assertEquals(Double.POSITIVE_INFINITY, none.psnr());
        assertThrows(IllegalArgumentException.class, () -> QualityProbes.estimate(t, 1.0));
        assertThrows(IllegalArgumentException.class, () -> new QualityProbes(0, 4));
        assertThrows(IllegalArgumentException.class, () -> new QualityProbes(0.5, 1));
    }

    @Test
    void wavesCoverEveryBucketOnceSpreadOverTheImage() {
        for (int n : new int[] {1, 2, 7, 64, 100}) {
            int[] order = WaveControl.spreadOrder(n);
            int[] sorted = order.clone();
            Arrays.sort(sorted);
            for (int i = 0; i < n; i++) {
                assertEquals(i, sorted[i], "not a permutation of " + n);
            }
            int[] starts = WaveControl.waveStarts(n);
            assertEquals(0, starts[0]);
            assertEquals(n, starts[starts.length - 1]);
            for (int w = 0; w + 1 < starts.length; w++) {
                assertTrue(starts[w] <= starts[w + 1]);
            }
        }
        // The first eighth of 64 buckets reaches both halves of the bucket order.
        int[] order = WaveControl.spreadOrder(64);
        assertTrue(Arrays.stream(order, 0, 8).anyMatch(b -> b >= 32) && Arrays.stream(order, 0, 8).anyMatch(b -> b < 32));
    }
}
