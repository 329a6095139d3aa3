package org.lass.training;

import org.lass.features.LabelKind;

/**
 * Instance weights proportional to the squared error a node leaves in its pixels when it is not
 * refined ({@link Balance#ERROR}), which is what RMSE and PSNR measure. A node at level k
 * (level 0 = one pixel) covers 4^-k pixels; its per-point squared error is the {@code mse}
 * label's score itself, and for the {@code mean} label (summed absolute RGB difference of the
 * mean colours) about {@code (score / 3)^2} (the per-channel difference, squared). The node's
 * area times its per-point error approximates what the pixel filter spreads into the image.
 * Weights are normalised to mean 1 over the training set (at the data's own proportions), with
 * a floor of {@value #FLOOR} so zero-score nodes are not weightless, then normalised again.
 */
public final class ErrorWeights {
    /** Smallest normalised weight: a node without error still counts a hundredth of an average one. */
    public static final double FLOOR = 0.01;

    private ErrorWeights() {
    }

    /** The unnormalised weight: area {@code 4^-level} pixels times the per-point squared error. */
    public static double raw(LabelKind kind, double level, double score) {
        double perPoint = kind == LabelKind.MSE ? score : (score / 3) * (score / 3);
        return Math.scalb(perPoint, -2 * (int) level);
    }

    /**
     * Normalised weights: {@code raw[i]} scaled to mean 1 under {@code base} weights, floored at
     * {@link #FLOOR}, scaled to mean 1 again. All ones when every raw weight is 0.
     */
    public static double[] normalised(double[] raw, double[] base) {
        double[] w = new double[raw.length];
        double total = 0;
        double mean = 0;
        for (int i = 0; i < raw.length; i++) {
            total += base[i];
            mean += base[i] * raw[i];
        }
        mean /= total;
        if (!(mean > 0)) {
            java.util.Arrays.fill(w, 1.0);
            return w;
        }
        double again = 0;
        for (int i = 0; i < raw.length; i++) {
            w[i] = Math.max(FLOOR, raw[i] / mean);
            again += base[i] * w[i];
        }
        again /= total;
        for (int i = 0; i < raw.length; i++) {
            w[i] /= again;
        }
        return w;
    }
}
