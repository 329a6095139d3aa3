package org.lass.gui;

import java.awt.image.BufferedImage;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.BooleanSupplier;
import java.util.function.LongSupplier;

import org.lass.metrics.ErrorMetrics;
import org.lass.image.ImageBuffer;
import org.lass.sampling.RenderCounters;
import org.sunflow.core.Display;
import org.sunflow.image.Color;

/**
 * One render as the preview window shows it, without Swing: the Sunflow {@link Display} its render
 * threads write to, the render's course (started, cancelled, finished, failed) and its status
 * line. Its parts keep the data: the {@link FrameBuffer} (pixels, buckets in progress, per-pixel
 * samples) and the {@link RenderStatus} (state, clock, cost, PSNR, status line, cancel). What the
 * image area draws is read through {@link #views()}, how far the render is through
 * {@link #progress()}. This class is their one lock and tells its listeners of every change;
 * render threads call it, so every method locks. It only uses {@link BufferedImage} (no window),
 * so it works headless.
 */
public final class PreviewModel implements Display {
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

    private final List<Runnable> listeners = new CopyOnWriteArrayList<>();
    private final FrameBuffer frame = new FrameBuffer();
    private final RenderStatus status;
    private final Views views = new Views();
    private final PreviewViews viewsShown;
    private final PreviewProgress progressShown;
    private long version;

    /** A model timed by {@link System#nanoTime()}. */
    public PreviewModel() {
        this(System::nanoTime);
    }

    /** A model timed by {@code clock} (nanoseconds), for tests. */
    public PreviewModel(LongSupplier clock) {
        this.status = new RenderStatus(clock);
        this.viewsShown = new PreviewViews(this, frame, views, status);
        this.progressShown = new PreviewProgress(this, frame, status);
    }

    /** What the image area draws of this render: the view, its heatmap and legend, the reference. */
    public PreviewViews views() {
        return viewsShown;
    }

    /** How far this render is and what it cost. */
    public PreviewProgress progress() {
        return progressShown;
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

    /** Runs a change under the lock, counts it, then tells the listeners (outside the lock). */
    void change(Runnable action) {
        synchronized (this) {
            action.run();
            version++;
        }
        tellListeners();
    }

    /** As {@link #change}, for an action that may change nothing: counted and told only when it returns true. */
    void changeIf(BooleanSupplier action) {
        boolean changed;
        synchronized (this) {
            changed = action.getAsBoolean();
            if (changed) {
                version++;
            }
        }
        if (changed) {
            tellListeners();
        }
    }

    private void tellListeners() {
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
        change(() -> {
            frame.begin(w, h, size);
            status.imageBegun();
            views.checkReference(frame);
        });
    }

    @Override
    public void imagePrepare(int x, int y, int w, int h, int id) {
        change(() -> frame.prepare(x, y, w, h, id));
    }

    @Override
    public void imageUpdate(int x, int y, int w, int h, Color[] data, float[] alpha) {
        change(() -> frame.update(x, y, w, h, data, alpha));
    }

    @Override
    public void imageFill(int x, int y, int w, int h, Color c, float alpha) {
        change(() -> frame.fill(x, y, w, h, c, alpha));
    }

    @Override
    public void imageEnd() {
        change(() -> {
            frame.clearBucketsInProgress();
            status.imageEnded();
        });
    }

    // ---- inputs besides the display -------------------------------------------------------

    /**
     * The per-pixel primary sample counts of the render (row-major, {@code width * height}; may
     * be the live array the sampler is filling) and the grid they were taken on.
     */
    public void setSamples(int[] samples, SampleLevels levels) {
        change(() -> frame.setSamples(samples, levels));
    }

    /**
     * The image to compare against (display-referred, e.g. a PNG, or a linear render), or null
     * for none. A reference whose size does not fit the image is kept but unused, and
     * {@link PreviewViews#referenceProblem()} says so.
     */
    public void setReference(ImageBuffer image, String name) {
        change(() -> {
            views.reference(image, name, frame);
            if (status.state() == RenderState.DONE && views.referenceFits() && frame.complete()) {
                status.errorReport(ErrorMetrics.compare(frame.linear(), image));
            } else if (!views.referenceFits()) {
                status.errorReport(null);
            }
        });
    }

    /** The window title (scene and policy). */
    public void setTitle(String text) {
        change(() -> status.title(text));
    }

    public synchronized String title() {
        return status.title();
    }

    /** A standing note in the status line (e.g. how to train), or null. */
    public void setNote(String text) {
        change(() -> status.note(text));
    }

    /** A one-off message (saved a file, an error), shown until the next render starts. */
    public void setMessage(String text) {
        change(() -> status.message(text));
    }

    public synchronized String message() {
        return status.message();
    }

    /** The phase of a render in several steps (a learning render's), shown in the status line; null for none. */
    public void setPhase(String text) {
        change(() -> status.phase(text));
    }

    public synchronized String phase() {
        return status.phase();
    }

    /**
     * Whether the render fills pixels progressively (Sunflow's {@code ipr} sampler) instead of
     * bucket by bucket: it is complete when every pixel has a colour.
     */
    public void setProgressive(boolean progressive) {
        change(() -> status.progressive(progressive));
    }

    // ---- render state and cancel ----------------------------------------------------------

    /** What {@link #requestCancel()} runs while a render is busy (stops the render's session). */
    public synchronized void setCancelAction(Runnable action) {
        status.cancelAction(action);
    }

    /** A render started (before its scene is loaded): clears the message, state RENDERING. */
    public void renderStarted() {
        change(status::started);
    }

    /**
     * Asks the running render to stop; true when a render was running and is now cancelling
     * (false when idle, finished or already cancelling). The cancel action runs outside the lock.
     */
    public boolean requestCancel() {
        Runnable action;
        synchronized (this) {
            action = status.cancel();
            if (action == null) {
                return false;
            }
            version++;
        }
        action.run();
        tellListeners();
        return true;
    }

    /** Whether cancel was asked for the render in progress (or the last one). */
    public synchronized boolean isCancelRequested() {
        return status.state() == RenderState.CANCELLING || status.state() == RenderState.CANCELLED;
    }

    /**
     * The render returned: DONE, or CANCELLED when cancel was asked for or not every bucket
     * arrived. Computes PSNR against the reference when the image is complete.
     */
    public void renderFinished(Cost renderCost) {
        change(() -> {
            status.finished(renderCost, status.progressive() ? frame.allPixels() : frame.complete());
            frame.clearBucketsInProgress();
            if (status.state() == RenderState.DONE && views.referenceFits()) {
                status.errorReport(ErrorMetrics.compare(frame.linear(), views.reference()));
            }
        });
    }

    /** The render failed with this (one-line) reason. */
    public void renderFailed(String reason) {
        change(() -> {
            status.failed(reason);
            frame.clearBucketsInProgress();
        });
    }

    public synchronized RenderState state() {
        return status.state();
    }

    /** The status line: state, buckets, samples per pixel, rays, time, PSNR, then notes. */
    public synchronized String statusText() {
        String problem = views.reference() != null && frame.hasImage() ? views.referenceProblem() : null;
        return status.text(frame, progressShown.samplesPerPixel(), problem);
    }

    // ---- the image ------------------------------------------------------------------------

    public synchronized int width() {
        return frame.width();
    }

    public synchronized int height() {
        return frame.height();
    }

    /** Whether an image has begun (there is something to draw or save). */
    public synchronized boolean hasImage() {
        return frame.hasImage();
    }

    /** A copy of the image as shown in the image view (opaque 8-bit RGB), or null before a render. */
    public synchronized BufferedImage displayImage() {
        return frame.hasImage() ? Views.copy(frame.display()) : null;
    }

    /** The image for saving: 8-bit, with alpha, as {@link ImageBuffer#toDisplayImage()}; null before a render. */
    public synchronized BufferedImage imageForSaving() {
        return frame.hasImage() ? frame.linear().toDisplayImage() : null;
    }

    /** The linear image so far (a copy is not made: read it only after the render). */
    public synchronized ImageBuffer linearImage() {
        return frame.linear();
    }
}
