package org.lass.gui;

import java.util.List;

import org.lass.metrics.ErrorReport;

/**
 * How far a {@link PreviewModel}'s render is and what it cost: buckets and pixels done, the
 * buckets in progress, time, samples per pixel, and after the render its cost and its error
 * against the reference. Safe to call from any thread: it reads under the model's lock. Get it
 * from {@link PreviewModel#progress()}.
 */
public final class PreviewProgress {
    private final PreviewModel model;
    private final FrameBuffer frame;
    private final RenderStatus status;

    PreviewProgress(PreviewModel model, FrameBuffer frame, RenderStatus status) {
        this.model = model;
        this.frame = frame;
        this.status = status;
    }

    public int bucketsDone() {
        synchronized (model) {
            return frame.bucketsDone();
        }
    }

    /** Buckets of the image: ceil(width / size) * ceil(height / size); 0 before a render. */
    public int totalBuckets() {
        synchronized (model) {
            return frame.totalBuckets();
        }
    }

    /** Pixels that received a colour. */
    public int renderedPixels() {
        synchronized (model) {
            return frame.renderedPixels();
        }
    }

    /** The buckets being rendered now, as {x, y, w, h}. */
    public List<int[]> bucketsInProgress() {
        synchronized (model) {
            return frame.bucketsInProgress();
        }
    }

    /** Seconds from imageBegin to imageEnd (or to now while rendering); 0 before a render. */
    public double elapsedSeconds() {
        synchronized (model) {
            return status.elapsedSeconds();
        }
    }

    /**
     * Primary samples per pixel: the sampler's own figure once the render finished, else the
     * mean of the per-pixel counts over the pixels rendered so far; NaN when unknown.
     */
    public double samplesPerPixel() {
        synchronized (model) {
            PreviewModel.Cost cost = status.cost();
            if (cost != null && cost.primarySamplesPerPixel() != null) {
                return cost.primarySamplesPerPixel();
            }
            return frame.meanSamples();
        }
    }

    /** Primary samples counted in pixel (x, y) so far, or -1 when unknown. */
    public int samplesAt(int x, int y) {
        synchronized (model) {
            int[] samples = frame.samples();
            if (samples == null || x < 0 || y < 0 || x >= frame.width() || y >= frame.height()) {
                return -1;
            }
            return samples[x + y * frame.width()];
        }
    }

    /** What the finished render cost, or null. */
    public PreviewModel.Cost cost() {
        synchronized (model) {
            return status.cost();
        }
    }

    /** Error figures against the reference after a complete render, or null. */
    public ErrorReport errorReport() {
        synchronized (model) {
            return status.errorReport();
        }
    }
}
