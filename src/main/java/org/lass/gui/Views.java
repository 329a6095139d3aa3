package org.lass.gui;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

import org.lass.metrics.ErrorMetrics;
import org.lass.metrics.Heatmap;
import org.lass.image.ImageBuffer;
import org.lass.sampling.RenderCounters;

/**
 * What the image area shows of a {@link FrameBuffer}: the chosen view, the reference image it
 * is compared with, the per-pixel values and heatmap of each view with its legend, cached until
 * the frame changes. Not thread-safe: {@link PreviewModel} and {@link PreviewViews} call it under
 * the model's lock.
 */
final class Views {
    private PreviewViews.ViewKind view = PreviewViews.ViewKind.IMAGE;
    private ImageBuffer reference;
    private String referenceName;
    private String referenceProblem = "no reference image";

    private double sharedMin = Double.NaN;
    private double sharedMax = Double.NaN;

    private long cachedVersion = -1;
    private PreviewViews.ViewKind cachedView;
    private BufferedImage cachedImage;
    private Heatmap cachedHeatmap;

    PreviewViews.ViewKind view() {
        return view;
    }

    void view(PreviewViews.ViewKind next) {
        if (next == PreviewViews.ViewKind.ERROR && referenceProblem != null) {
            throw new IllegalArgumentException("the error view needs a reference image: " + referenceProblem);
        }
        view = next;
    }

    void reference(ImageBuffer image, String name, FrameBuffer frame) {
        reference = image;
        referenceName = image == null ? null : name;
        checkReference(frame);
    }

    ImageBuffer reference() {
        return reference;
    }

    String referenceName() {
        return referenceName;
    }

    /** Rechecks the reference against the frame's size; leaves the error view when it no longer fits. */
    void checkReference(FrameBuffer frame) {
        referenceProblem = null;
        if (reference == null) {
            referenceProblem = "no reference image";
        } else if (frame.hasImage() && (reference.width() != frame.width() || reference.height() != frame.height())) {
            referenceProblem = "reference " + referenceName + " is " + reference.width() + "x" + reference.height()
                    + ", the render is " + frame.width() + "x" + frame.height();
        }
        if (view == PreviewViews.ViewKind.ERROR && referenceProblem != null) {
            view = PreviewViews.ViewKind.IMAGE;
        }
    }

    /** A legend range for the samples and error views shared with another render (NaN: the data's own). */
    boolean sharedRange(double min, double max) {
        if (Double.compare(min, sharedMin) == 0 && Double.compare(max, sharedMax) == 0) {
            return false;
        }
        sharedMin = min;
        sharedMax = max;
        return true;
    }

    String referenceProblem() {
        return referenceProblem;
    }

    boolean referenceFits() {
        return reference != null && referenceProblem == null;
    }

    List<PreviewViews.ViewKind> available() {
        List<PreviewViews.ViewKind> views = new ArrayList<>(
                List.of(PreviewViews.ViewKind.IMAGE, PreviewViews.ViewKind.SAMPLES, PreviewViews.ViewKind.LEVELS));
        if (referenceFits()) {
            views.add(PreviewViews.ViewKind.ERROR);
        }
        return views;
    }

    /** The per-pixel numbers of a view (NaN where not rendered or unknown); null for the image view. */
    float[] valuesOf(PreviewViews.ViewKind which, FrameBuffer frame) {
        if (!frame.hasImage() || which == PreviewViews.ViewKind.IMAGE) {
            return null;
        }
        float[] values = new float[frame.width() * frame.height()];
        Arrays.fill(values, Float.NaN);
        int[] samples = frame.samples();
        SampleLevels levels = frame.levels();
        switch (which) {
            case SAMPLES:
                if (samples != null) {
                    for (int p = 0; p < values.length; p++) {
                        if (frame.isRendered(p)) {
                            values[p] = samples[p];
                        }
                    }
                }
                break;
            case LEVELS:
                if (samples != null && levels != null) {
                    for (int p = 0; p < values.length; p++) {
                        if (frame.isRendered(p)) {
                            values[p] = levels.deepestLevel(samples[p]);
                        }
                    }
                }
                break;
            case ERROR:
                if (referenceFits()) {
                    float[] error = ErrorMetrics.perPixelError(frame.linear(), reference);
                    for (int p = 0; p < values.length; p++) {
                        if (frame.isRendered(p)) {
                            values[p] = error[p];
                        }
                    }
                }
                break;
            default:
                break;
        }
        return values;
    }

    Heatmap heatmap(FrameBuffer frame, long version) {
        refresh(frame, version);
        return cachedHeatmap;
    }

    /** The current view's picture (shared: do not change it); null before a render. */
    BufferedImage image(FrameBuffer frame, long version) {
        refresh(frame, version);
        return cachedImage;
    }

    private void refresh(FrameBuffer frame, long version) {
        if (cachedVersion == version && cachedView == view) {
            return;
        }
        cachedVersion = version;
        cachedView = view;
        cachedHeatmap = null;
        if (!frame.hasImage()) {
            cachedImage = null;
            return;
        }
        if (view == PreviewViews.ViewKind.IMAGE) {
            cachedImage = copy(frame.display());
            return;
        }
        cachedHeatmap = buildHeatmap(view, valuesOf(view, frame), frame);
        if (view != PreviewViews.ViewKind.LEVELS && Double.isFinite(sharedMin) && Double.isFinite(sharedMax)
                && sharedMin < sharedMax) {
            cachedHeatmap = cachedHeatmap.withRange(sharedMin, sharedMax);
        }
        cachedImage = cachedHeatmap.render();
    }

    private static Heatmap buildHeatmap(PreviewViews.ViewKind which, float[] values, FrameBuffer frame) {
        int width = frame.width();
        int height = frame.height();
        switch (which) {
            case SAMPLES:
                return Heatmap.of(values, width, height, "primary samples / pixel").withDiscrete(true);
            case LEVELS: {
                Heatmap h = Heatmap.of(values, width, height, "deepest refine level (smallest L: 4^L >= samples)")
                        .withDiscrete(true);
                SampleLevels levels = frame.levels();
                if (levels != null) {
                    int low = Math.min(0, levels.minDepth());
                    int high = Math.max(0, levels.maxDepth());
                    if (low < high) {
                        h = h.withRange(low, high);
                    }
                }
                return h;
            }
            default:
                return Heatmap.of(values, width, height, "summed |RGB error| / pixel");
        }
    }

    /** A sentence under the view saying what it shows and how to read it. */
    String legendText(PreviewModel.Cost cost) {
        switch (view) {
            case IMAGE:
                return "The image as Sunflow delivers it, bucket by bucket (outlined while in progress).";
            case SAMPLES:
                return "Primary samples (eye rays) per pixel; range: smallest to largest so far"
                        + (Double.isFinite(sharedMin) ? " of both renders" : "") + ". Grey: not rendered yet.";
            case LEVELS:
                return levelLegend(cost);
            default:
                return "Summed |RGB| difference from " + referenceName
                        + " (display-referred, 0..3); range: smallest to largest so far. Grey: not rendered yet.";
        }
    }

    private static String levelLegend(PreviewModel.Cost cost) {
        StringBuilder text = new StringBuilder("Deepest level per pixel from its n grid samples: the smallest L with"
                + " 4^L >= n (n=1: 0, 2-4: 1, 5-16: 2, 17-64: 3), 0 = pixel corners only; neighbours' shared"
                + " edge samples can round a pixel up.");
        RenderCounters counters = cost == null ? null : cost.counters();
        if (counters != null && counters.levels() > 0) {
            text.append(" Nodes refined/visited:");
            for (int i = 0; i < counters.levels(); i++) {
                long visited = counters.nodesVisited[i];
                long refined = counters.nodesRefined[i];
                text.append(String.format(Locale.ROOT, " L%d %d/%d (%.1f%%)", counters.topLevel + i, refined, visited,
                        visited == 0 ? 0.0 : 100.0 * refined / visited));
                if (i + 1 < counters.levels()) {
                    text.append(',');
                }
            }
            text.append('.');
        }
        return text.toString();
    }

    static BufferedImage copy(BufferedImage image) {
        BufferedImage copy = new BufferedImage(image.getWidth(), image.getHeight(), BufferedImage.TYPE_INT_RGB);
        copy.setData(image.getRaster());
        return copy;
    }
}
