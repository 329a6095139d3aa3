package org.lass.gui;

import org.lass.sampling.RenderSession;
import org.lass.sampling.SamplerSettings;
import org.sunflow.core.Display;
import org.sunflow.image.Color;

/**
 * Forwards a render to a {@link PreviewModel} and hands the model the session's live per-pixel
 * sample counts as soon as the sampler has made them (the sampler calls imageBegin before it
 * publishes them, so the first bucket does the binding).
 */
final class SessionDisplay implements Display {
    private final PreviewModel model;
    private final RenderSession session;
    private volatile boolean bound;

    SessionDisplay(PreviewModel model, RenderSession session) {
        this.model = model;
        this.session = session;
    }

    @Override
    public void imageBegin(int w, int h, int bucketSize) {
        bound = false;
        model.imageBegin(w, h, bucketSize);
    }

    @Override
    public void imagePrepare(int x, int y, int w, int h, int id) {
        bind();
        model.imagePrepare(x, y, w, h, id);
    }

    @Override
    public void imageUpdate(int x, int y, int w, int h, Color[] data, float[] alpha) {
        bind();
        model.imageUpdate(x, y, w, h, data, alpha);
    }

    @Override
    public void imageFill(int x, int y, int w, int h, Color c, float alpha) {
        model.imageFill(x, y, w, h, c, alpha);
    }

    @Override
    public void imageEnd() {
        bind();
        model.imageEnd();
    }

    /** Gives the model the final sample counts and grid (call after the render returned). */
    void bindFinal() {
        bound = false;
        bind();
    }

    private void bind() {
        if (bound || session == null) {
            return;
        }
        synchronized (this) {
            if (bound) {
                return;
            }
            int[] samples = session.samplesPerPixel();
            SamplerSettings s = session.settings();
            if (samples != null && s != null && samples.length == model.width() * model.height()) {
                model.setSamples(samples, new SampleLevels(s.minDepth, s.maxDepth, s.samplesPerPoint));
                bound = true;
            }
        }
    }
}
