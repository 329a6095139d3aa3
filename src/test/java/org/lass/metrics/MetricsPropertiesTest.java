package org.lass.metrics;

import org.lass.image.ImageBuffer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.Tuple;
import org.lass.grid.DisplayColour;

/** Properties of the error metrics and the display transform, over generated small images. */
class MetricsPropertiesTest {
    private static final int TRIES = 200;

    /**
     * Same-sized images as plain data, so that a failing case prints its values.
     *
     * @param linear per image, whether its values are linear radiance or display-referred
     */
    record Images(int width, int height, List<float[]> rgb, List<Boolean> linear) {
        ImageBuffer image(int i) {
            ImageBuffer image = linear.get(i)
                    ? ImageBuffer.linear(width, height) : ImageBuffer.displayReferred(width, height);
            float[] data = rgb.get(i);
            for (int p = 0; p < width * height; p++) {
                image.setRgb(p % width, p / width, data[3 * p], data[3 * p + 1], data[3 * p + 2]);
            }
            return image;
        }

        @Override
        public String toString() {
            StringBuilder text = new StringBuilder(width + "x" + height);
            for (int i = 0; i < rgb.size(); i++) {
                text.append(linear.get(i) ? " linear" : " display").append(Arrays.toString(rgb.get(i)));
            }
            return text.toString();
        }
    }

    /** Mostly ordinary radiance, sometimes any float at all, NaN and infinities included. */
    private static Arbitrary<Float> channelValues() {
        return Arbitraries.frequencyOf(
                Tuple.of(8, Arbitraries.floats().between(-0.25f, 2f)),
                Tuple.of(1, Arbitraries.floats().withStandardSpecialValues()),
                Tuple.of(1, Arbitraries.integers().map(Float::intBitsToFloat)));
    }

    private static Arbitrary<Images> images(int count) {
        Arbitrary<Integer> sides = Arbitraries.integers().between(1, 5);
        return Combinators.combine(sides, sides).as((w, h) -> new int[] {w, h}).flatMap(size -> {
            Arbitrary<float[]> data = channelValues().array(float[].class).ofSize(3 * size[0] * size[1]);
            return Combinators.combine(data.list().ofSize(count),
                    Arbitraries.of(true, false).list().ofSize(count))
                    .as((rgb, linear) -> new Images(size[0], size[1], rgb, linear));
        });
    }

    @Provide
    Arbitrary<Images> pairs() {
        return images(2);
    }

    @Provide
    Arbitrary<Images> triples() {
        return images(3);
    }

    @Provide
    Arbitrary<Images> singles() {
        return images(1);
    }

    /** Any float: special values, every bit pattern (NaN payloads, subnormals), ordinary values. */
    @Provide
    Arbitrary<Float> anyFloat() {
        return Arbitraries.oneOf(
                Arbitraries.floats().withStandardSpecialValues(),
                Arbitraries.integers().map(Float::intBitsToFloat),
                Arbitraries.floats().between(-1f, 4f));
    }

    @Property(tries = TRIES)
    void metricsAreSymmetric(@ForAll("pairs") Images images) {
        ImageBuffer a = images.image(0);
        ImageBuffer b = images.image(1);
        assertEquals(ErrorMetrics.compare(a, b), ErrorMetrics.compare(b, a));
    }

    @Property(tries = TRIES)
    void identicalImagesHaveZeroError(@ForAll("singles") Images images) {
        ErrorReport report = ErrorMetrics.compare(images.image(0), images.image(0));
        assertEquals(0.0, report.rmse());
        assertEquals(Double.POSITIVE_INFINITY, report.psnr());
        assertEquals(0.0, report.maxPixelError());
        assertEquals(0, report.visibleErrorPixels());
    }

    @Property(tries = TRIES)
    void metricsAreBoundedAndNeverNaN(@ForAll("pairs") Images images) {
        ErrorReport report = ErrorMetrics.compare(images.image(0), images.image(1));
        long pixels = (long) images.width() * images.height();
        assertEquals(pixels, report.pixels());
        assertTrue(report.rmse() >= 0 && report.rmse() <= 1, "rmse " + report.rmse());
        assertTrue(report.maxPixelError() >= 0 && report.maxPixelError() <= 3,
                "max pixel error " + report.maxPixelError());
        assertTrue(report.visibleErrorPixels() >= 0 && report.visibleErrorPixels() <= pixels);
        assertTrue(report.nonFinitePixels() >= 0 && report.nonFinitePixels() <= pixels);
        assertTrue(report.psnr() >= 0, "psnr " + report.psnr()); // rmse <= 1 means psnr >= 0
        // The largest pixel error bounds the RMSE: each pixel's squared error <= its summed error^2.
        assertTrue(report.rmse() <= report.maxPixelError() + 1e-12);
        if (report.maxPixelError() <= ErrorMetrics.VISIBLE_ERROR_THRESHOLD) {
            assertEquals(0, report.visibleErrorPixels());
        }
    }

    @Property(tries = TRIES)
    void psnrFallsAsRmseRises(@ForAll("triples") Images images) {
        ImageBuffer reference = images.image(0);
        ErrorReport first = ErrorMetrics.compare(images.image(1), reference);
        ErrorReport second = ErrorMetrics.compare(images.image(2), reference);
        if (first.rmse() < second.rmse()) {
            assertTrue(first.psnr() > second.psnr(), first + " vs " + second);
        } else if (first.rmse() > second.rmse()) {
            assertTrue(first.psnr() < second.psnr(), first + " vs " + second);
        } else {
            assertEquals(first.psnr(), second.psnr());
        }
    }

    @Property(tries = TRIES)
    void displayValuesAreFiniteAndInUnitRange(@ForAll("singles") Images images) {
        for (float v : images.image(0).displayPixels()) {
            assertTrue(v >= 0f && v <= 1f, "display value " + v);
        }
        float[] errors = ErrorMetrics.perPixelError(images.image(0), ImageBuffer.linear(
                images.width(), images.height()));
        for (float e : errors) {
            assertTrue(e >= 0f && e <= 3f, "pixel error " + e);
        }
    }

    @Property(tries = TRIES)
    void encodeIsInUnitRangeAndFinite(@ForAll("anyFloat") float linear) {
        float encoded = DisplayColour.encode(linear);
        assertTrue(Float.isFinite(encoded), "encode(" + linear + ") = " + encoded);
        assertTrue(encoded >= 0f && encoded <= 1f, "encode(" + linear + ") = " + encoded);
    }

    @Property(tries = TRIES)
    void encodeIsMonotone(@ForAll("anyFloat") float a, @ForAll("anyFloat") float b) {
        if (Float.isNaN(a) || Float.isNaN(b)) {
            return; // NaN has no order; it is covered by the range property
        }
        float low = Math.min(a, b);
        float high = Math.max(a, b);
        assertTrue(DisplayColour.encode(low) <= DisplayColour.encode(high),
                "encode(" + low + ") > encode(" + high + ")");
    }

    @Property(tries = TRIES)
    void encodeIsMonotoneOnOrdinaryRadiance(@ForAll("radianceSteps") List<Float> steps) {
        // A rising sequence of radiance values in the range renders actually produce.
        List<Float> sorted = new ArrayList<>(steps);
        sorted.sort(null);
        for (int i = 1; i < sorted.size(); i++) {
            assertTrue(DisplayColour.encode(sorted.get(i - 1)) <= DisplayColour.encode(sorted.get(i)),
                    "not monotone at " + sorted.get(i - 1) + ", " + sorted.get(i));
        }
    }

    @Provide
    Arbitrary<List<Float>> radianceSteps() {
        return Arbitraries.floats().between(0f, 1.5f).list().ofMinSize(2).ofMaxSize(20);
    }

    @Property(tries = TRIES)
    void heatmapColourBrightensWithValue(@ForAll("anyFloat") float a, @ForAll("anyFloat") float b) {
        if (!Float.isFinite(a) || !Float.isFinite(b)) {
            return;
        }
        Heatmap map = Heatmap.of(new float[] {-1f, 3f}, 2, 1, "value");
        float low = Math.min(a, b);
        float high = Math.max(a, b);
        assertTrue(luminance(map.colourOf(low)) <= luminance(map.colourOf(high)),
                "colour of " + low + " brighter than of " + high);
    }

    private static double luminance(int rgb) {
        return 0.2126 * ((rgb >> 16) & 0xff) + 0.7152 * ((rgb >> 8) & 0xff) + 0.0722 * (rgb & 0xff);
    }
}
