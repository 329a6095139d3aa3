package org.lass.gui;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.LongSupplier;

import org.lass.grid.DisplayColour;
import org.lass.metrics.ErrorMetrics;
import org.lass.metrics.ErrorReport;
import org.lass.metrics.Heatmap;
import org.lass.metrics.ImageBuffer;
import org.lass.sampling.RenderCounters;
import org.sunflow.core.Display;
import org.sunflow.image.Color;

/**
 * Everything the preview window shows, without Swing: the image as buckets arrive, the buckets
 * in progress, per-pixel primary samples, the current view with its legend, progress, the
 * status line and the cancel state. It is a Sunflow {@link Display}, so a render can write into
 * it directly; Sunflow calls the display methods from its render threads, so every method
 * locks. It only uses {@link BufferedImage} (no window), so it works headless.
 *
 * <p>Views other than the image are drawn with {@link Heatmap}; pixels not rendered yet are
 * non-finite there and show grey.
 */
public final class PreviewModel implements Display {
    /** What the image area shows. */
    public enum View {
        IMAGE("Image"),
        SAMPLES("Samples per pixel"),
        LEVELS("Deepest refine level"),
        ERROR("Error vs reference");

        private final String label;

        View(String label) {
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

    /** Where the render is. */
    public enum RenderState {
        /** Nothing rendered yet. */
        IDLE,
        /** A render runs (loading the scene, or rendering buckets). */
        RENDERING,
        /** Cancel was asked for; the render stops after its current buckets. */
        CANCELLING,
        /** The render stopped early because it was cancelled. */
        CANCELLED,
        /** The render completed. */
        DONE,
        /** The render failed; {@link #message()} says why. */
        FAILED;

        /** Whether a render is running (or stopping). */
        public boolean busy() {
            return this == RENDERING || this == CANCELLING;
        }
    }

    /** What a finished render cost, as far as the caller knows it (null fields: unknown). */
    public record Cost(Double primarySamplesPerPixel, Long totalRays, RenderCounters counters) {
    }

    /** Grid facts needed to read per-pixel sample counts: aa depths and rays per grid point. */
    public record SampleGrid(int minDepth, int maxDepth, int samplesPerPoint) {
        public SampleGrid {
            if (samplesPerPoint < 1) {
                throw new IllegalArgumentException("samples per grid point must be >= 1, got " + samplesPerPoint);
            }
            if (maxDepth < minDepth) {
                throw new IllegalArgumentException("aa max depth " + maxDepth + " is below min depth " + minDepth);
            }
        }
    }

    private final LongSupplier clock;
    private final List<Runnable> listeners = new CopyOnWriteArrayList<>();

    private int width;
    private int height;
    private int bucketSize;
    private int totalBuckets;
    private int bucketsDone;
    private ImageBuffer linear;
    private BufferedImage displayImage;
    private boolean[] rendered;
    private int renderedCount;
    private final Map<Integer, int[]> bucketsInProgress = new LinkedHashMap<>();

    private int[] samplesPerPixel;
    private SampleGrid grid;
    private ImageBuffer reference;
    private String referenceName;
    private String referenceProblem;

    private View view = View.IMAGE;
    private RenderState state = RenderState.IDLE;
    private Runnable cancelAction;
    private String title = "";
    private String note;
    private String message;
    private boolean imageBegun;
    private long beginNanos = -1;
    private long endNanos = -1;
    private Cost cost;
    private ErrorReport errorReport;

    private long version;
    private long cachedVersion = -1;
    private View cachedView;
    private BufferedImage cachedImage;
    private Heatmap cachedHeatmap;

    /** A model timed by {@link System#nanoTime()}. */
    public PreviewModel() {
        this(System::nanoTime);
    }

    /** A model timed by {@code clock} (nanoseconds), for tests. */
    public PreviewModel(LongSupplier clock) {
        this.clock = clock;
    }

    // ---- listeners ------------------------------------------------------------------------

    /**
     * Calls {@code listener} after every change, on the thread that made it (often a render
     * thread): it should only note that a repaint is due.
     */
    public void addListener(Runnable listener) {
        listeners.add(listener);
    }

    public void removeListener(Runnable listener) {
        listeners.remove(listener);
    }

    private void changed() {
        version++;
    }

    private void fire() {
        for (Runnable listener : listeners) {
            listener.run();
        }
    }

    /** Increases with every change; a painter can skip work when it has not moved. */
    public synchronized long version() {
        return version;
    }

    // ---- Sunflow display ------------------------------------------------------------------

    @Override
    public void imageBegin(int w, int h, int size) {
        synchronized (this) {
            if (w <= 0 || h <= 0) {
                throw new IllegalArgumentException("image size must be positive, got " + w + "x" + h);
            }
            width = w;
            height = h;
            bucketSize = Math.max(1, size);
            totalBuckets = ceilDiv(w, bucketSize) * ceilDiv(h, bucketSize);
            bucketsDone = 0;
            linear = ImageBuffer.linear(w, h);
            displayImage = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
            rendered = new boolean[w * h];
            renderedCount = 0;
            bucketsInProgress.clear();
            samplesPerPixel = null;
            beginNanos = clock.getAsLong();
            endNanos = -1;
            imageBegun = true;
            if (!state.busy()) {
                state = RenderState.RENDERING;
            }
            cost = null;
            errorReport = null;
            checkReference();
            if (view == View.ERROR && referenceProblem != null) {
                view = View.IMAGE;
            }
            changed();
        }
        fire();
    }

    @Override
    public void imagePrepare(int x, int y, int w, int h, int id) {
        synchronized (this) {
            bucketsInProgress.put(id, new int[] {x, y, w, h});
            changed();
        }
        fire();
    }

    @Override
    public void imageUpdate(int x, int y, int w, int h, Color[] data, float[] alpha) {
        synchronized (this) {
            checkInside(x, y, w, h);
            int[] row = new int[w];
            for (int j = 0; j < h; j++) {
                for (int i = 0; i < w; i++) {
                    int source = i + j * w;
                    float[] rgb = data[source].getRGB();
                    setPixel(x + i, y + j, rgb[0], rgb[1], rgb[2], alpha == null ? 1f : alpha[source]);
                    row[i] = displayRgb(rgb[0], rgb[1], rgb[2]);
                }
                displayImage.setRGB(x, y + j, w, 1, row, 0, w);
            }
            removeBucket(x, y, w, h);
            bucketsDone = Math.min(totalBuckets, bucketsDone + 1);
            changed();
        }
        fire();
    }

    @Override
    public void imageFill(int x, int y, int w, int h, Color c, float alpha) {
        synchronized (this) {
            checkInside(x, y, w, h);
            float[] rgb = c.getRGB();
            int colour = displayRgb(rgb[0], rgb[1], rgb[2]);
            for (int j = 0; j < h; j++) {
                for (int i = 0; i < w; i++) {
                    setPixel(x + i, y + j, rgb[0], rgb[1], rgb[2], alpha);
                    displayImage.setRGB(x + i, y + j, colour);
                }
            }
            changed();
        }
        fire();
    }

    @Override
    public void imageEnd() {
        synchronized (this) {
            bucketsInProgress.clear();
            endNanos = clock.getAsLong();
            changed();
        }
        fire();
    }

    private void setPixel(int x, int y, float r, float g, float b, float a) {
        linear.setRgb(x, y, r, g, b);
        linear.setAlpha(x, y, a);
        int p = x + y * width;
        if (!rendered[p]) {
            rendered[p] = true;
            renderedCount++;
        }
    }

    private void checkInside(int x, int y, int w, int h) {
        if (linear == null) {
            throw new IllegalStateException("imageUpdate before imageBegin");
        }
        if (x < 0 || y < 0 || w < 0 || h < 0 || x + w > width || y + h > height) {
            throw new IndexOutOfBoundsException("bucket " + w + "x" + h + " at (" + x + ", " + y
                    + ") lies outside the " + width + "x" + height + " image");
        }
    }

    /** Forgets the bucket in progress that covers this area (Sunflow keys prepare by thread). */
    private void removeBucket(int x, int y, int w, int h) {
        bucketsInProgress.values().removeIf(b -> b[0] == x && b[1] == y && b[2] == w && b[3] == h);
    }

    /** Packed 8-bit RGB of a linear colour, encoded and rounded as {@link ImageBuffer#toDisplayImage}. */
    static int displayRgb(float r, float g, float b) {
        return (to8Bit(DisplayColour.encode(r)) << 16) | (to8Bit(DisplayColour.encode(g)) << 8)
                | to8Bit(DisplayColour.encode(b));
    }

    private static int to8Bit(float unit) {
        int v = (int) (unit * 255f + 0.5);
        return v < 0 ? 0 : Math.min(v, 255);
    }

    // ---- inputs besides the display -------------------------------------------------------

    /**
     * The per-pixel primary sample counts of the render (row-major, {@code width * height}; may
     * be the live array the sampler is filling) and the grid they were taken on.
     */
    public void setSamples(int[] samples, SampleGrid sampleGrid) {
        synchronized (this) {
            samplesPerPixel = samples;
            grid = sampleGrid;
            changed();
        }
        fire();
    }

    /**
     * The image to compare against (display-referred, e.g. a PNG), or null for none. A reference
     * whose size does not fit the image is kept but unused, and {@link #referenceProblem()} says so.
     */
    public void setReference(ImageBuffer image, String name) {
        synchronized (this) {
            reference = image;
            referenceName = image == null ? null : name;
            checkReference();
            if (view == View.ERROR && referenceProblem != null) {
                view = View.IMAGE;
            }
            changed();
        }
        fire();
    }

    private void checkReference() {
        referenceProblem = null;
        if (reference == null) {
            referenceProblem = "no reference image";
        } else if (linear != null && (reference.width() != width || reference.height() != height)) {
            referenceProblem = "reference " + referenceName + " is " + reference.width() + "x" + reference.height()
                    + ", the render is " + width + "x" + height;
        }
    }

    /** Why the error view is unavailable, or null when it is available. */
    public synchronized String referenceProblem() {
        return referenceProblem;
    }

    /** The window title (scene and policy). */
    public void setTitle(String text) {
        synchronized (this) {
            title = text == null ? "" : text;
            changed();
        }
        fire();
    }

    public synchronized String title() {
        return title;
    }

    /** A standing note in the status line (e.g. how to train), or null. */
    public void setNote(String text) {
        synchronized (this) {
            note = text;
            changed();
        }
        fire();
    }

    /** A one-off message (saved a file, an error), shown until the next render starts. */
    public void setMessage(String text) {
        synchronized (this) {
            message = text;
            changed();
        }
        fire();
    }

    public synchronized String message() {
        return message;
    }

    // ---- render state and cancel ----------------------------------------------------------

    /** What {@link #requestCancel()} runs while a render is busy (stops the render's session). */
    public synchronized void setCancelAction(Runnable action) {
        cancelAction = action;
    }

    /** A render started (before its scene is loaded): clears the message, state RENDERING. */
    public void renderStarted() {
        synchronized (this) {
            state = RenderState.RENDERING;
            imageBegun = false;
            message = null;
            cost = null;
            errorReport = null;
            changed();
        }
        fire();
    }

    /**
     * Asks the running render to stop; true when a render was running and is now cancelling
     * (false when idle, finished or already cancelling). The cancel action runs outside the lock.
     */
    public boolean requestCancel() {
        Runnable action;
        synchronized (this) {
            if (state != RenderState.RENDERING) {
                return false;
            }
            state = RenderState.CANCELLING;
            action = cancelAction;
            changed();
        }
        if (action != null) {
            action.run();
        }
        fire();
        return true;
    }

    /** Whether cancel was asked for the render in progress (or the last one). */
    public synchronized boolean isCancelRequested() {
        return state == RenderState.CANCELLING || state == RenderState.CANCELLED;
    }

    /**
     * The render returned: DONE, or CANCELLED when cancel was asked for or not every bucket
     * arrived. Computes PSNR against the reference when the image is complete.
     */
    public void renderFinished(Cost renderCost) {
        synchronized (this) {
            boolean complete = imageBegun && bucketsDone >= totalBuckets && renderedCount == width * height;
            state = state == RenderState.CANCELLING || !complete ? RenderState.CANCELLED : RenderState.DONE;
            cost = renderCost;
            if (endNanos < 0 && beginNanos >= 0) {
                endNanos = clock.getAsLong();
            }
            bucketsInProgress.clear();
            if (state == RenderState.DONE && reference != null && referenceProblem == null) {
                errorReport = ErrorMetrics.compare(linear, reference);
            }
            changed();
        }
        fire();
    }

    /** The render failed with this (one-line) reason. */
    public void renderFailed(String reason) {
        synchronized (this) {
            state = RenderState.FAILED;
            message = "error: " + reason;
            if (endNanos < 0 && beginNanos >= 0) {
                endNanos = clock.getAsLong();
            }
            bucketsInProgress.clear();
            changed();
        }
        fire();
    }

    public synchronized RenderState state() {
        return state;
    }

    // ---- progress and status --------------------------------------------------------------

    public synchronized int width() {
        return width;
    }

    public synchronized int height() {
        return height;
    }

    /** Whether an image has begun (there is something to draw or save). */
    public synchronized boolean hasImage() {
        return linear != null;
    }

    public synchronized int bucketsDone() {
        return bucketsDone;
    }

    /** Buckets of the image: ceil(width / size) * ceil(height / size); 0 before a render. */
    public synchronized int totalBuckets() {
        return totalBuckets;
    }

    /** Pixels that received a colour. */
    public synchronized int renderedPixels() {
        return renderedCount;
    }

    /** The buckets being rendered now, as {x, y, w, h}. */
    public synchronized List<int[]> bucketsInProgress() {
        List<int[]> copy = new ArrayList<>();
        for (int[] b : bucketsInProgress.values()) {
            copy.add(b.clone());
        }
        return copy;
    }

    /** Seconds from imageBegin to imageEnd (or to now while rendering); 0 before a render. */
    public synchronized double elapsedSeconds() {
        if (beginNanos < 0) {
            return 0;
        }
        long end = endNanos >= 0 ? endNanos : clock.getAsLong();
        return (end - beginNanos) / 1e9;
    }

    /**
     * Primary samples per pixel: the sampler's own figure once the render finished, else the
     * mean of the per-pixel counts over the pixels rendered so far; NaN when unknown.
     */
    public synchronized double samplesPerPixel() {
        if (cost != null && cost.primarySamplesPerPixel() != null) {
            return cost.primarySamplesPerPixel();
        }
        if (samplesPerPixel == null || renderedCount == 0) {
            return Double.NaN;
        }
        long sum = 0;
        for (int p = 0; p < rendered.length; p++) {
            if (rendered[p]) {
                sum += samplesPerPixel[p];
            }
        }
        return (double) sum / renderedCount;
    }

    /** Error figures against the reference after a complete render, or null. */
    public synchronized ErrorReport errorReport() {
        return errorReport;
    }

    /** The status line: state, buckets, samples per pixel, rays, time, PSNR, then notes. */
    public synchronized String statusText() {
        List<String> parts = new ArrayList<>();
        parts.add(stateWord());
        if (totalBuckets > 0) {
            parts.add("buckets " + bucketsDone + "/" + totalBuckets);
        }
        double spp = samplesPerPixel();
        if (!Double.isNaN(spp)) {
            parts.add(String.format(Locale.ROOT, "%.3f samples/px", spp));
        }
        if (cost != null && cost.totalRays() != null) {
            parts.add(String.format(Locale.ROOT, "%,d rays", cost.totalRays()));
        }
        if (beginNanos >= 0) {
            parts.add(String.format(Locale.ROOT, "%.2f s", elapsedSeconds()));
        }
        if (errorReport != null) {
            parts.add("PSNR " + errorReport.psnrText());
        } else if (reference != null && referenceProblem != null && linear != null) {
            parts.add(referenceProblem);
        }
        if (message != null) {
            parts.add(message);
        }
        if (note != null) {
            parts.add(note);
        }
        return String.join("  |  ", parts);
    }

    private String stateWord() {
        switch (state) {
            case IDLE:
                return "ready";
            case RENDERING:
                if (!imageBegun) {
                    return "loading scene";
                }
                return endNanos < 0 ? "rendering" : "finishing";
            case CANCELLING:
                return "cancelling";
            case CANCELLED:
                return "cancelled";
            case DONE:
                return "done";
            default:
                return "failed";
        }
    }

    // ---- views ----------------------------------------------------------------------------

    public synchronized View view() {
        return view;
    }

    /** The views that have data now: image and samples always, error only with a fitting reference. */
    public synchronized List<View> availableViews() {
        List<View> views = new ArrayList<>(List.of(View.IMAGE, View.SAMPLES, View.LEVELS));
        if (reference != null && referenceProblem == null) {
            views.add(View.ERROR);
        }
        return views;
    }

    /**
     * Switches the view.
     *
     * @throws IllegalArgumentException for the error view without a reference that fits
     */
    public void setView(View next) {
        synchronized (this) {
            if (next == View.ERROR && referenceProblem != null) {
                throw new IllegalArgumentException("the error view needs a reference image: " + referenceProblem);
            }
            view = next;
            changed();
        }
        fire();
    }

    /**
     * The per-pixel numbers the current heatmap view shows (row-major, NaN where not rendered or
     * unknown), or null for the image view and before a render.
     */
    public synchronized float[] viewValues() {
        return valuesOf(view);
    }

    /** The per-pixel numbers of a view, as {@link #viewValues()}. */
    public synchronized float[] valuesOf(View which) {
        if (linear == null || which == View.IMAGE) {
            return null;
        }
        float[] values = new float[width * height];
        Arrays.fill(values, Float.NaN);
        switch (which) {
            case SAMPLES:
                if (samplesPerPixel != null) {
                    for (int p = 0; p < values.length; p++) {
                        if (rendered[p]) {
                            values[p] = samplesPerPixel[p];
                        }
                    }
                }
                break;
            case LEVELS:
                if (samplesPerPixel != null && grid != null) {
                    for (int p = 0; p < values.length; p++) {
                        if (rendered[p]) {
                            values[p] = deepestLevel(samplesPerPixel[p], grid);
                        }
                    }
                }
                break;
            case ERROR:
                if (reference != null && referenceProblem == null) {
                    float[] error = ErrorMetrics.perPixelError(linear, reference);
                    for (int p = 0; p < values.length; p++) {
                        if (rendered[p]) {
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

    /**
     * The deepest level a pixel's samples show: with {@code n} grid points in the pixel (its
     * count divided by the rays per point), the smallest {@code L} with {@code 4^L >= n}, capped
     * at the aa max depth; a pixel with no grid point of its own is at the aa min depth (below
     * zero: nodes larger than a pixel). A pixel refined uniformly to level L holds exactly 4^L
     * points; shared edge points from refined neighbours can add a few, which this rounds up.
     */
    public static int deepestLevel(int samples, SampleGrid sampleGrid) {
        int points = samples / sampleGrid.samplesPerPoint();
        if (points <= 0) {
            return Math.min(0, sampleGrid.minDepth());
        }
        int level = 0;
        long capacity = 1;
        while (capacity < points) {
            capacity *= 4;
            level++;
        }
        return Math.min(level, Math.max(0, sampleGrid.maxDepth()));
    }

    /** The heatmap of the current view (legend range included), or null for the image view. */
    public synchronized Heatmap heatmap() {
        refreshCache();
        return cachedHeatmap;
    }

    /** The low end of the current view's legend, NaN for the image view. */
    public synchronized double legendMin() {
        Heatmap h = heatmap();
        return h == null ? Double.NaN : h.rangeMin();
    }

    /** The high end of the current view's legend, NaN for the image view. */
    public synchronized double legendMax() {
        Heatmap h = heatmap();
        return h == null ? Double.NaN : h.rangeMax();
    }

    /** A sentence under the view saying what it shows and how to read it. */
    public synchronized String legendText() {
        switch (view) {
            case IMAGE:
                return "The image as Sunflow delivers it, bucket by bucket (outlined while in progress).";
            case SAMPLES:
                return "Primary samples (eye rays) per pixel; range: smallest to largest so far."
                        + " Grey: not rendered yet.";
            case LEVELS:
                return levelLegend();
            default:
                return "Summed |RGB| difference from " + referenceName
                        + " (display-referred, 0..3); range: smallest to largest so far. Grey: not rendered yet.";
        }
    }

    private String levelLegend() {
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

    /**
     * What the image area draws for the current view: the image (RGB, opaque), or the heatmap
     * with its legend strip; null before a render. The image is shared: do not change it.
     */
    public synchronized BufferedImage viewImage() {
        refreshCache();
        return cachedImage;
    }

    private void refreshCache() {
        if (cachedVersion == version && cachedView == view) {
            return;
        }
        cachedVersion = version;
        cachedView = view;
        cachedHeatmap = null;
        if (linear == null) {
            cachedImage = null;
            return;
        }
        if (view == View.IMAGE) {
            cachedImage = copy(displayImage);
            return;
        }
        cachedHeatmap = buildHeatmap(view, valuesOf(view));
        cachedImage = cachedHeatmap.render();
    }

    private Heatmap buildHeatmap(View which, float[] values) {
        switch (which) {
            case SAMPLES:
                return Heatmap.of(values, width, height, "primary samples / pixel").withDiscrete(true);
            case LEVELS: {
                Heatmap h = Heatmap.of(values, width, height, "deepest refine level (smallest L: 4^L >= samples)")
                        .withDiscrete(true);
                if (grid != null) {
                    int low = Math.min(0, grid.minDepth());
                    int high = Math.max(0, grid.maxDepth());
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

    /** A copy of the image as shown in the image view (opaque 8-bit RGB), or null before a render. */
    public synchronized BufferedImage displayImage() {
        return displayImage == null ? null : copy(displayImage);
    }

    /** The image for saving: 8-bit, with alpha, as {@link ImageBuffer#toDisplayImage()}; null before a render. */
    public synchronized BufferedImage imageForSaving() {
        return linear == null ? null : linear.toDisplayImage();
    }

    /** The linear image so far (a copy is not made: read it only after the render). */
    public synchronized ImageBuffer linearImage() {
        return linear;
    }

    private static BufferedImage copy(BufferedImage image) {
        BufferedImage copy = new BufferedImage(image.getWidth(), image.getHeight(), BufferedImage.TYPE_INT_RGB);
        copy.setData(image.getRaster());
        return copy;
    }

    private static int ceilDiv(int a, int b) {
        return (a + b - 1) / b;
    }
}
