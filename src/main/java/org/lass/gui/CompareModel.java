package org.lass.gui;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.lass.metrics.ErrorMetrics;
import org.lass.metrics.Heatmap;
import org.lass.image.ImageBuffer;

/**
 * Two renders of one scene with two policies (A and B, each a {@link PreviewModel}) and how the
 * image area shows them: A alone, B alone, side by side, as a wipe (A left of the divider, B
 * right), or their difference. Both follow one view (image, samples, levels, error), so a wipe
 * of the samples view shows where each policy spends its samples. The status line gives each
 * side's samples per pixel, time and PSNR against the reference, and B's ratios to A. No Swing:
 * tested headless.
 */
public final class CompareModel {
    /** How the two renders are shown. */
    public enum Mode {
        A("A only"),
        B("B only"),
        SIDE_BY_SIDE("Side by side"),
        WIPE("Wipe"),
        DIFFERENCE("Difference A-B");

        private final String label;

        Mode(String label) {
            this.label = label;
        }

        @Override
        public String toString() {
            return label;
        }
    }

    /** Screen pixels between the two images side by side. */
    public static final int GAP = 4;
    /** The wipe's divider colour (a one-pixel column). */
    public static final int DIVIDER = 0xffff00;

    private final PreviewModel a;
    private final PreviewModel b;
    private Mode mode = Mode.SIDE_BY_SIDE;
    private double wipe = 0.5;

    public CompareModel(PreviewModel a, PreviewModel b) {
        this.a = a;
        this.b = b;
    }

    public PreviewModel a() {
        return a;
    }

    public PreviewModel b() {
        return b;
    }

    public synchronized Mode mode() {
        return mode;
    }

    public synchronized void setMode(Mode next) {
        mode = next;
    }

    /** Where the wipe divides, as a share of the width in [0, 1]. */
    public synchronized double wipe() {
        return wipe;
    }

    public synchronized void setWipe(double share) {
        if (!(share >= 0 && share <= 1)) {
            throw new IllegalArgumentException("the wipe position must be in [0, 1], got " + share);
        }
        wipe = share;
    }

    /** The wipe's divider column in image pixels for an image {@code width} wide. */
    public static int wipeColumn(double share, int width) {
        return (int) Math.round(share * width);
    }

    /** Sets the view of both sides; a view one side lacks (error without reference) is refused. */
    public void setView(PreviewViews.ViewKind view) {
        if (!a.views().available().contains(view) || !b.views().available().contains(view)) {
            throw new IllegalArgumentException("both renders need the " + view + " view (the error view needs a"
                    + " reference of their size)");
        }
        a.views().show(view);
        b.views().show(view);
    }

    /** Sets one reference for both sides. */
    public void setReference(ImageBuffer reference, String name) {
        a.setReference(reference, name);
        b.setReference(reference, name);
    }

    /** Version that changes when either side changes. */
    public long version() {
        return a.version() * 31 + b.version();
    }

    /** The picture for the image area in the current mode; null when a side needed has no image yet. */
    public BufferedImage image() {
        Mode m;
        double share;
        synchronized (this) {
            m = mode;
            share = wipe;
        }
        shareRange();
        BufferedImage left = a.views().image();
        BufferedImage right = b.views().image();
        switch (m) {
            case A:
                return left;
            case B:
                return right;
            case DIFFERENCE:
                return difference();
            case WIPE:
                if (left != null && right != null && left.getWidth() == right.getWidth()
                        && left.getHeight() == right.getHeight()) {
                    return wipe(left, right, share, a.width());
                }
                return sideBySide(left, right);
            default:
                return sideBySide(left, right);
        }
    }

    /** Puts the samples and error views of both sides on one legend range (the union of their data). */
    private void shareRange() {
        PreviewViews.ViewKind view = a.views().current();
        if (view != PreviewViews.ViewKind.SAMPLES && view != PreviewViews.ViewKind.ERROR || view != b.views().current()) {
            a.views().shareRange(Double.NaN, Double.NaN);
            b.views().shareRange(Double.NaN, Double.NaN);
            return;
        }
        double low = Double.POSITIVE_INFINITY;
        double high = Double.NEGATIVE_INFINITY;
        for (PreviewModel side : List.of(a, b)) {
            float[] values = side.views().valuesOf(view);
            if (values != null) {
                for (float v : values) {
                    if (Float.isFinite(v)) {
                        low = Math.min(low, v);
                        high = Math.max(high, v);
                    }
                }
            }
        }
        if (low < high) {
            a.views().shareRange(low, high);
            b.views().shareRange(low, high);
        }
    }

    /** A left of {@code gap}, then B; the background fills what neither covers. */
    static BufferedImage sideBySide(BufferedImage left, BufferedImage right) {
        if (left == null || right == null) {
            return left != null ? left : right;
        }
        int w = left.getWidth() + GAP + right.getWidth();
        int h = Math.max(left.getHeight(), right.getHeight());
        BufferedImage out = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                out.setRGB(x, y, ImagePanel.BACKGROUND);
            }
        }
        copy(left, out, 0);
        copy(right, out, left.getWidth() + GAP);
        return out;
    }

    /**
     * Columns left of the divider from A, the divider, then B (same sizes). The divider sits at
     * the share of the rendered width {@code imageWidth} (a heatmap's legend can be wider).
     */
    static BufferedImage wipe(BufferedImage left, BufferedImage right, double share, int imageWidth) {
        int w = left.getWidth();
        int h = left.getHeight();
        int divider = wipeColumn(share, Math.min(w, imageWidth));
        BufferedImage out = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int rgb = x < divider ? left.getRGB(x, y) : right.getRGB(x, y);
                out.setRGB(x, y, x == divider && divider > 0 && divider < w ? DIVIDER : rgb & 0xffffff);
            }
        }
        return out;
    }

    private static void copy(BufferedImage from, BufferedImage to, int x0) {
        for (int y = 0; y < from.getHeight(); y++) {
            for (int x = 0; x < from.getWidth(); x++) {
                to.setRGB(x0 + x, y, from.getRGB(x, y) & 0xffffff);
            }
        }
    }

    /**
     * Per pixel, the summed absolute display-referred RGB difference of A and B (0..3), NaN
     * where either side has no complete image; null before both have one of one size.
     */
    public float[] differenceValues() {
        ImageBuffer left = a.hasImage() ? a.linearImage() : null;
        ImageBuffer right = b.hasImage() ? b.linearImage() : null;
        if (left == null || right == null || left.width() != right.width() || left.height() != right.height()) {
            return null;
        }
        synchronized (a) {
            synchronized (b) {
                return ErrorMetrics.perPixelError(left, right);
            }
        }
    }

    private BufferedImage difference() {
        float[] values = differenceValues();
        if (values == null) {
            return null;
        }
        ImageBuffer left = a.linearImage();
        return Heatmap.of(values, left.width(), left.height(), "summed |RGB| difference A - B").render();
    }

    /** "A policy: spp, time, PSNR | B ...: ... | B/A: samples x, time x". */
    public String statusText() {
        List<String> parts = new ArrayList<>();
        parts.add("A " + side(a));
        parts.add("B " + side(b));
        double sa = a.progress().samplesPerPixel();
        double sb = b.progress().samplesPerPixel();
        if (a.state() == PreviewModel.RenderState.DONE && b.state() == PreviewModel.RenderState.DONE) {
            String ratio = String.format(Locale.ROOT, "B/A samples %.3fx, time %.2fx", sb / sa,
                    b.progress().elapsedSeconds() / Math.max(1e-9, a.progress().elapsedSeconds()));
            if (a.progress().errorReport() != null && b.progress().errorReport() != null) {
                ratio += String.format(Locale.ROOT, ", PSNR %+.2f dB",
                        b.progress().errorReport().psnr() - a.progress().errorReport().psnr());
            }
            parts.add(ratio);
        }
        return String.join("  |  ", parts);
    }

    private static String side(PreviewModel m) {
        String policy = m.title().contains(" - ") ? m.title().substring(m.title().indexOf(" - ") + 3) : m.title();
        StringBuilder text = new StringBuilder(policy.isEmpty() ? "(not rendered)" : policy);
        text.append(": ").append(m.state().toString().toLowerCase(Locale.ROOT));
        double spp = m.progress().samplesPerPixel();
        if (!Double.isNaN(spp)) {
            text.append(String.format(Locale.ROOT, ", %.3f spp", spp));
        }
        if (m.hasImage()) {
            text.append(String.format(Locale.ROOT, ", %.2f s", m.progress().elapsedSeconds()));
        }
        if (m.progress().errorReport() != null) {
            text.append(", PSNR ").append(m.progress().errorReport().psnrText()).append(" dB");
        }
        return text.toString();
    }
}
