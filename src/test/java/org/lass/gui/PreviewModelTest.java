package org.lass.gui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;

import org.lass.metrics.ErrorMetrics;
import org.lass.metrics.Heatmap;
import org.lass.image.ImageBuffer;
import org.lass.sampling.RenderCounters;
import org.junit.jupiter.api.Test;
import org.sunflow.image.Color;

/** The preview's view state without a window: a 5x3 image in buckets of 2, filled by hand. */
class PreviewModelTest {
    private static final int W = 5;
    private static final int H = 3;
    private static final int BUCKET = 2;

    private final AtomicLong now = new AtomicLong(1_000_000_000L);
    private final PreviewModel model = new PreviewModel(now::get);

    /** The colour of pixel (x, y) in the hand-made image: a ramp, some over 1. */
    private static float[] colour(int x, int y) {
        return new float[] {0.1f * x, 0.3f * y, x == 4 && y == 2 ? 2.5f : 0.05f};
    }

    /** Sends one bucket (prepare, then update) starting at (x, y). */
    private void sendBucket(int x, int y) {
        int w = Math.min(BUCKET, W - x);
        int h = Math.min(BUCKET, H - y);
        model.imagePrepare(x, y, w, h, 0);
        Color[] data = new Color[w * h];
        float[] alpha = new float[w * h];
        for (int j = 0; j < h; j++) {
            for (int i = 0; i < w; i++) {
                float[] c = colour(x + i, y + j);
                data[i + j * w] = new Color(c[0], c[1], c[2]);
                alpha[i + j * w] = 1f;
            }
        }
        model.imageUpdate(x, y, w, h, data, alpha);
    }

    private void sendAll() {
        for (int y = 0; y < H; y += BUCKET) {
            for (int x = 0; x < W; x += BUCKET) {
                sendBucket(x, y);
            }
        }
    }

    private static ImageBuffer expectedLinear() {
        ImageBuffer b = ImageBuffer.linear(W, H);
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                float[] c = colour(x, y);
                b.setRgb(x, y, c[0], c[1], c[2]);
            }
        }
        return b;
    }

    @Test
    void progressCountsBucketsAndTracksBucketsInProgress() {
        model.renderStarted();
        model.imageBegin(W, H, BUCKET);
        assertEquals(3 * 2, model.progress().totalBuckets());
        assertEquals(0, model.progress().bucketsDone());
        model.imagePrepare(2, 0, 2, 2, 7);
        assertEquals(1, model.progress().bucketsInProgress().size());
        assertArrayEquals(new int[] {2, 0, 2, 2}, model.progress().bucketsInProgress().get(0));
        sendBucket(2, 0);
        assertEquals(0, model.progress().bucketsInProgress().size());
        assertEquals(1, model.progress().bucketsDone());
        assertEquals(4, model.progress().renderedPixels());
        assertTrue(model.statusText().contains("buckets 1/6"), model.statusText());
        sendAll();
        // The bucket at (2, 0) came twice; progress never passes the total.
        assertEquals(6, model.progress().bucketsDone());
        assertEquals(W * H, model.progress().renderedPixels());
    }

    @Test
    void imageViewShowsTheDisplayReferredColoursOfEachBucket() {
        model.imageBegin(W, H, BUCKET);
        sendBucket(0, 0);
        BufferedImage partial = model.views().image();
        BufferedImage expected = expectedLinear().toDisplayImage();
        assertEquals(expected.getRGB(1, 1) & 0xffffff, partial.getRGB(1, 1) & 0xffffff);
        assertEquals(0, partial.getRGB(3, 2) & 0xffffff, "not yet rendered pixels stay black");
        sendAll();
        BufferedImage image = model.views().image();
        assertEquals(W, image.getWidth());
        assertEquals(H, image.getHeight());
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                assertEquals(expected.getRGB(x, y) & 0xffffff, image.getRGB(x, y) & 0xffffff, "pixel " + x + "," + y);
            }
        }
        assertNull(model.views().heatmap());
        assertTrue(Double.isNaN(model.views().legendMin()));
    }

    @Test
    void samplesViewShowsCountsOfRenderedPixelsWithTheirRange() {
        model.imageBegin(W, H, BUCKET);
        int[] samples = new int[W * H];
        for (int p = 0; p < samples.length; p++) {
            samples[p] = 1 + (p % 4) * 3;
        }
        model.setSamples(samples, new SampleLevels(0, 2, 1));
        sendBucket(0, 0);
        model.views().show(PreviewViews.ViewKind.SAMPLES);
        float[] values = model.views().values();
        // Pixels 0, 1 (row 0) and 5, 6 (row 1) are rendered.
        assertEquals(1f, values[0]);
        assertEquals(4f, values[1]);
        assertEquals(1f + 5 % 4 * 3, values[5]);
        assertTrue(Float.isNaN(values[2]), "unrendered pixels are NaN (grey)");
        assertEquals(1, model.views().legendMin());
        assertEquals(7, model.views().legendMax());
        sendAll();
        assertEquals(1, model.views().legendMin());
        assertEquals(10, model.views().legendMax());
        Heatmap heatmap = model.views().heatmap();
        BufferedImage image = model.views().image();
        assertEquals(heatmap.imageWidth(), image.getWidth());
        assertEquals(H + Heatmap.LEGEND_HEIGHT, image.getHeight());
        for (int p = 0; p < samples.length; p++) {
            assertEquals(heatmap.colourOf(samples[p]), image.getRGB(p % W, p / W) & 0xffffff);
        }
        // The mean over rendered pixels is the samples-per-pixel figure until the sampler's own arrives.
        double mean = java.util.Arrays.stream(samples).average().orElseThrow();
        assertEquals(mean, model.progress().samplesPerPixel(), 1e-12);
        model.renderFinished(new PreviewModel.Cost(3.25, 1234L, null));
        assertEquals(3.25, model.progress().samplesPerPixel());
        assertTrue(model.statusText().contains("3.250 samples/px"), model.statusText());
        assertTrue(model.statusText().contains("1,234 rays"), model.statusText());
    }

    @Test
    void deepestLevelIsTheSmallestLevelWhoseCapacityHoldsTheSamples() {
        SampleLevels aa02 = new SampleLevels(0, 2, 1);
        assertEquals(0, aa02.deepestLevel(1));
        assertEquals(1, aa02.deepestLevel(2));
        assertEquals(1, aa02.deepestLevel(4));
        assertEquals(2, aa02.deepestLevel(5));
        assertEquals(2, aa02.deepestLevel(16));
        assertEquals(2, aa02.deepestLevel(17), "capped at the aa max depth");
        SampleLevels twoRays = new SampleLevels(0, 3, 2);
        assertEquals(1, twoRays.deepestLevel(8), "counts are divided by the rays per grid point");
        assertEquals(3, twoRays.deepestLevel(34));
        SampleLevels coarse = new SampleLevels(-1, 1, 1);
        assertEquals(-1, coarse.deepestLevel(0), "no own sample: nodes larger than a pixel");
    }

    @Test
    void levelViewMapsSamplesToLevelsOnTheFixedRangeOfTheDepths() {
        model.imageBegin(W, H, BUCKET);
        int[] samples = new int[W * H];
        int[] counts = {1, 2, 4, 5, 16};
        for (int p = 0; p < samples.length; p++) {
            samples[p] = counts[p % counts.length];
        }
        model.setSamples(samples, new SampleLevels(0, 2, 1));
        sendAll();
        model.views().show(PreviewViews.ViewKind.LEVELS);
        float[] values = model.views().values();
        for (int p = 0; p < samples.length; p++) {
            assertEquals(new SampleLevels(0, 2, 1).deepestLevel(samples[p]), values[p], 0);
        }
        assertEquals(0, model.views().legendMin());
        assertEquals(2, model.views().legendMax());
        assertTrue(model.views().heatmap().isFixedRange());
        assertTrue(model.views().legendText().contains("4^L"), model.views().legendText());
        RenderCounters counters = new RenderCounters(0, 2);
        counters.nodesVisited[0] = 15;
        counters.nodesRefined[0] = 3;
        counters.nodesVisited[1] = 12;
        counters.nodesRefined[1] = 6;
        model.renderFinished(new PreviewModel.Cost(null, null, counters));
        assertTrue(model.views().legendText().contains("L0 3/15 (20.0%)"), model.views().legendText());
        assertTrue(model.views().legendText().contains("L1 6/12 (50.0%)"), model.views().legendText());
    }

    @Test
    void errorViewNeedsAReferenceOfTheSameSizeAndGivesPsnr() {
        model.imageBegin(W, H, BUCKET);
        assertFalse(model.views().available().contains(PreviewViews.ViewKind.ERROR));
        assertThrows(IllegalArgumentException.class, () -> model.views().show(PreviewViews.ViewKind.ERROR));

        model.setReference(ImageBuffer.displayReferred(W + 1, H), "wrong.png");
        assertNotNull(model.views().referenceProblem());
        assertTrue(model.views().referenceProblem().contains("6x3"), model.views().referenceProblem());
        assertFalse(model.views().available().contains(PreviewViews.ViewKind.ERROR));

        ImageBuffer reference = ImageBuffer.displayReferred(W, H);
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                reference.setRgb(x, y, 0.5f, 0.5f, 0.5f);
            }
        }
        model.setReference(reference, "ref.png");
        assertNull(model.views().referenceProblem());
        model.views().show(PreviewViews.ViewKind.ERROR);
        sendBucket(0, 0);
        float[] partial = model.views().values();
        assertTrue(Float.isNaN(partial[W * H - 1]));
        sendAll();
        float[] errors = ErrorMetrics.perPixelError(expectedLinear(), reference);
        assertArrayEquals(errors, model.views().values(), 1e-6f);
        double low = Double.MAX_VALUE;
        double high = -Double.MAX_VALUE;
        for (float e : errors) {
            low = Math.min(low, e);
            high = Math.max(high, e);
        }
        assertEquals(low, model.views().legendMin(), 1e-6);
        assertEquals(high, model.views().legendMax(), 1e-6);

        model.renderFinished(new PreviewModel.Cost(1.0, 10L, null));
        assertEquals(PreviewModel.RenderState.DONE, model.state());
        double psnr = ErrorMetrics.compare(expectedLinear(), reference).psnr();
        assertEquals(psnr, model.progress().errorReport().psnr(), 1e-9);
        assertTrue(model.statusText().contains("PSNR"), model.statusText());

        // A render of another size leaves the error view.
        model.imageBegin(W, H + 1, BUCKET);
        assertEquals(PreviewViews.ViewKind.IMAGE, model.views().current());
        assertNotNull(model.views().referenceProblem());
    }

    @Test
    void cancelRunsTheActionOnceAndTheRenderEndsCancelled() {
        AtomicInteger cancels = new AtomicInteger();
        model.setCancelAction(cancels::incrementAndGet);
        assertFalse(model.requestCancel(), "nothing to cancel before a render");
        model.renderStarted();
        model.imageBegin(W, H, BUCKET);
        sendBucket(0, 0);
        assertTrue(model.requestCancel());
        assertFalse(model.requestCancel(), "a second request while cancelling does nothing");
        assertEquals(1, cancels.get());
        assertEquals(PreviewModel.RenderState.CANCELLING, model.state());
        assertTrue(model.isCancelRequested());
        model.imageEnd();
        model.renderFinished(null);
        assertEquals(PreviewModel.RenderState.CANCELLED, model.state());
        assertTrue(model.statusText().startsWith("cancelled"), model.statusText());
        assertTrue(model.statusText().contains("buckets 1/6"), model.statusText());
    }

    @Test
    void aRenderMissingBucketsIsNotReportedDone() {
        model.renderStarted();
        model.imageBegin(W, H, BUCKET);
        sendBucket(0, 0);
        model.imageEnd();
        model.renderFinished(null);
        assertEquals(PreviewModel.RenderState.CANCELLED, model.state());
    }

    @Test
    void elapsedTimeRunsFromBeginToEnd() {
        model.renderStarted();
        assertTrue(model.statusText().startsWith("loading scene"), model.statusText());
        model.imageBegin(W, H, BUCKET);
        now.addAndGet(1_500_000_000L);
        assertEquals(1.5, model.progress().elapsedSeconds(), 1e-9);
        sendAll();
        now.addAndGet(500_000_000L);
        model.imageEnd();
        now.addAndGet(7_000_000_000L);
        assertEquals(2.0, model.progress().elapsedSeconds(), 1e-9, "the clock stops at imageEnd");
        model.renderFinished(null);
        assertEquals(PreviewModel.RenderState.DONE, model.state());
        assertTrue(model.statusText().contains("2.00 s"), model.statusText());
    }

    @Test
    void failuresAreShownInTheStatus() {
        model.renderStarted();
        model.renderFailed("scene file not found: x.sc");
        assertEquals(PreviewModel.RenderState.FAILED, model.state());
        assertTrue(model.statusText().contains("error: scene file not found: x.sc"), model.statusText());
    }

    @Test
    void listenersHearEveryChange() {
        AtomicInteger calls = new AtomicInteger();
        model.addListener(calls::incrementAndGet);
        long before = model.version();
        model.imageBegin(W, H, BUCKET);
        sendBucket(0, 0);
        assertEquals(3, calls.get());
        assertTrue(model.version() > before);
    }

    @Test
    void bucketsOutsideTheImageAreRefused() {
        Color[] data = {new Color(1, 1, 1)};
        assertThrows(IllegalStateException.class, () -> model.imageUpdate(0, 0, 1, 1, data, new float[] {1}));
        model.imageBegin(W, H, BUCKET);
        assertThrows(IndexOutOfBoundsException.class, () -> model.imageUpdate(W, 0, 1, 1, data, new float[] {1}));
        assertThrows(IllegalArgumentException.class, () -> model.imageBegin(0, 3, 2));
    }

    @Test
    void savedImageKeepsAlpha() {
        model.imageBegin(W, H, BUCKET);
        Color[] data = {new Color(0.5f, 0.5f, 0.5f)};
        model.imageUpdate(0, 0, 1, 1, data, new float[] {0f});
        BufferedImage saved = model.imageForSaving();
        assertTrue(saved.getColorModel().hasAlpha());
        assertEquals(0, saved.getRGB(0, 0) >>> 24);
        assertEquals(0xff, saved.getRGB(1, 0) >>> 24);
    }
}
