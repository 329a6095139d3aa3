package org.lass.scene;

import org.sunflow.core.Display;
import org.sunflow.image.Color;

/** Hands every call to several displays in turn (for example an image file and a preview window). */
public final class TeeDisplay implements Display {
    private final Display[] targets;

    public TeeDisplay(Display... targets) {
        this.targets = targets.clone();
    }

    @Override
    public void imageBegin(int w, int h, int bucketSize) {
        for (Display d : targets) {
            d.imageBegin(w, h, bucketSize);
        }
    }

    @Override
    public void imagePrepare(int x, int y, int w, int h, int id) {
        for (Display d : targets) {
            d.imagePrepare(x, y, w, h, id);
        }
    }

    @Override
    public void imageUpdate(int x, int y, int w, int h, Color[] data, float[] alpha) {
        for (Display d : targets) {
            d.imageUpdate(x, y, w, h, data, alpha);
        }
    }

    @Override
    public void imageFill(int x, int y, int w, int h, Color c, float alpha) {
        for (Display d : targets) {
            d.imageFill(x, y, w, h, c, alpha);
        }
    }

    @Override
    public void imageEnd() {
        for (Display d : targets) {
            d.imageEnd();
        }
    }
}
