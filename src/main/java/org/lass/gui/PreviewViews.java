package org.lass.gui;

import java.awt.image.BufferedImage;
import java.util.List;

import org.lass.metrics.Heatmap;
import org.lass.image.ImageBuffer;

/**
 * What the image area draws of a {@link PreviewModel}'s render: the chosen view, its per-pixel
 * values, heatmap and legend, the picture to draw, and the reference the error view compares
 * with. Safe to call from any thread: it reads under the model's lock, and a change it makes
 * (the view, a shared legend range) tells the model's listeners. Get it from
 * {@link PreviewModel#views()}.
 *
 * <p>Views other than the image are drawn with {@link Heatmap}; pixels not rendered yet are
 * non-finite there and show grey.
 */
public final class PreviewViews {
    /**
     * What the image area shows: a kind of view (not {@code render.RenderJob.View}, a render's live
     * view, which the window is).
     */
    public enum ViewKind {
        IMAGE("Image"),
        SAMPLES("Samples per pixel"),
        LEVELS("Deepest refine level"),
        ERROR("Error vs reference");

        private final String label;

        ViewKind(String label) {
            this.label = label;
        }

        /** The name shown in the view selector. */
        public String label() {
            return label;
        }

        @Override
        public String toString() {
            return label;
        }
    }

    private final PreviewModel model;
    private final FrameBuffer frame;
    private final Views views;
    private final RenderStatus status;

    PreviewViews(PreviewModel model, FrameBuffer frame, Views views, RenderStatus status) {
        this.model = model;
        this.frame = frame;
        this.views = views;
        this.status = status;
    }

    public ViewKind current() {
        synchronized (model) {
            return views.view();
        }
    }

    /** The views that have data now: image and samples always, error only with a fitting reference. */
    public List<ViewKind> available() {
        synchronized (model) {
            return views.available();
        }
    }

    /**
     * Switches the view.
     *
     * @throws IllegalArgumentException for the error view without a reference that fits
     */
    public void show(ViewKind next) {
        model.change(() -> views.view(next));
    }

    /**
     * The per-pixel numbers the current heatmap view shows (row-major, NaN where not rendered or
     * unknown), or null for the image view and before a render.
     */
    public float[] values() {
        synchronized (model) {
            return views.valuesOf(views.view(), frame);
        }
    }

    /** The per-pixel numbers of a view, as {@link #values()}. */
    public float[] valuesOf(ViewKind which) {
        synchronized (model) {
            return views.valuesOf(which, frame);
        }
    }

    /**
     * Draws the samples and error views on this legend range (a comparison shares one between its
     * two renders); NaN for the range of this render's own data. No change when already set.
     */
    public void shareRange(double min, double max) {
        model.changeIf(() -> views.sharedRange(min, max));
    }

    /** The heatmap of the current view (legend range included), or null for the image view. */
    public Heatmap heatmap() {
        synchronized (model) {
            return views.heatmap(frame, model.version());
        }
    }

    /** The low end of the current view's legend, NaN for the image view. */
    public double legendMin() {
        Heatmap h = heatmap();
        return h == null ? Double.NaN : h.rangeMin();
    }

    /** The high end of the current view's legend, NaN for the image view. */
    public double legendMax() {
        Heatmap h = heatmap();
        return h == null ? Double.NaN : h.rangeMax();
    }

    /** A sentence under the view saying what it shows and how to read it. */
    public String legendText() {
        synchronized (model) {
            return views.legendText(status.cost());
        }
    }

    /**
     * What the image area draws for the current view: the image (RGB, opaque), or the heatmap
     * with its legend strip; null before a render. The image is shared: do not change it.
     */
    public BufferedImage image() {
        synchronized (model) {
            return views.image(frame, model.version());
        }
    }

    /** The reference image, or null. */
    public ImageBuffer reference() {
        synchronized (model) {
            return views.reference();
        }
    }

    /** The reference's name, or null. */
    public String referenceName() {
        synchronized (model) {
            return views.referenceName();
        }
    }

    /** Why the error view is unavailable, or null when it is available. */
    public String referenceProblem() {
        synchronized (model) {
            return views.referenceProblem();
        }
    }
}
