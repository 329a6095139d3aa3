package org.lass.sampling;

import org.lass.grid.DisplayColour;
import org.lass.grid.SampleGrid;

/**
 * One render thread's {@link QualityProbes} at work: after a bucket's policy has decided, it
 * measures the drawn pixels' error against full depth by tracing some of their filled points, and
 * puts every point back as the policy left it.
 */
final class PixelProbe {
    private final SamplerSettings settings;
    private final QualityProbes probes;
    private final GridTracer tracer;
    private final SampleGrid probeScratch = new SampleGrid(1, 1, 0, 0);
    /** Coverage from which a pixel counts as fully covered (its written colour is its colour). */
    static final double FULL_COVER = 0.999;
    private final int[] windowPoint;
    private final float[] windowWeight;
    private SampleGrid grid;

    PixelProbe(SamplerSettings settings, QualityProbes probes, GridTracer tracer) {
        this.settings = settings;
        this.probes = probes;
        this.tracer = tracer;
        int side = 2 * settings.filterBorder + 1;
        windowPoint = new int[side * side];
        windowWeight = new float[side * side];
    }

    /**
     * For each drawn pixel of the bucket, two of its filter's points drawn by their weights: each
     * the policy filled is traced, compared with its filled colour and put back as it was (the
     * image does not change). The pixel is the weighted mean of its points, so its squared error
     * is the sum over pairs of points of weight times weight times error times error: the two
     * points' error product when they differ estimates the pairs of distinct points, and each
     * point's weight times its own squared error the pairs of a point with itself, so that one
     * lone point in error costs no variance. Summed over drawn pixels, an estimate of the image's
     * error with no model of how errors cluster.
     */
    void measure(SampleGrid g, int bx, int by, int bw, int bh, int border) {
        grid = g;
        SamplerSettings s = settings;
        int fs = s.filterBorder;
        int side = 2 * fs + 1;
        float[] weights = new float[side * side];
        int[] points = new int[side * side];
        float[] first = new float[4];
        double[] slope = new double[3];
        double[] leftOut = new double[3];
        double[] lastError = new double[3];
        int[] picked = new int[Math.max(2, probes.pointsPerPixel())];
        float[][] errs = new float[Math.max(2, probes.pointsPerPixel())][4];
        int shift = border - fs;
        int x0 = bx * s.bucketSize;
        int y0 = by * s.bucketSize;
        double[] chance = drawChances(bw, bh, x0, y0, shift);
        long drawn = 0;
        long traced = 0;
        double sum = 0;
        double sumSquares = 0;
        float cy = s.imageHeight - (y0 + 0.5f);
        for (int y = 0; y < bh; y++, cy--) {
            float cx = x0 + 0.5f;
            for (int x = 0; x < bw; x++, cx++) {
                double chanceHere = chance[x + y * bw];
                long draw = probes.key(x0 + x, y0 + y);
                if (!(QualityProbes.uniform(draw) < chanceHere)) {
                    continue;
                }
                drawn++;
                int n = 0;
                float total = 0;
                float filled = 0;
                double vr = 0;
                double vg = 0;
                double vb = 0;
                double va = 0;
                int inWindow = window(x, y, shift, cx, cy);
                for (int k = 0; k < inWindow; k++) {
                    int p = windowPoint[k];
                    float f = windowWeight[k];
                    if (grid.hasColour(p)) {
                        vr += f * grid.red[p];
                        vg += f * grid.green[p];
                        vb += f * grid.blue[p];
                    }
                    va += f * grid.alpha[p];
                    total += f;
                    // Only filled points can be in error: the draws are among them.
                    if (f > 0 && grid.state[p] != SampleGrid.SAMPLED) {
                        filled += f;
                        weights[n] = filled;
                        points[n++] = p;
                    }
                }
                if (n == 0) {
                    continue;
                }
                // The pixel as written: colour over coverage. A point's error moves both, so each
                // is taken to the written pixel's error to first order (toWritten).
                double cover = va / total;
                double[] v = {vr / total, vg / total, vb / total};
                if (cover > 0) {
                    for (int c = 0; c < 3; c++) {
                        v[c] /= cover;
                    }
                }
                double share = filled / total;
                double e;
                if (probes.pointsPerPixel() == 0) {
                    // Every point: the pixel's linear error exactly, at the slope.
                    double lr = 0;
                    double lg = 0;
                    double lb = 0;
                    for (int k = 0; k < n; k++) {
                        traced += probeError(points[k], first);
                        toWritten(first, v, cover);
                        double a = weightOf(weights, k, filled);
                        lr += a * first[0];
                        lg += a * first[1];
                        lb += a * first[2];
                    }
                    secants(v, share * lr, share * lg, share * lb, slope);
                    lastError[0] = share * lr;
                    lastError[1] = share * lg;
                    lastError[2] = share * lb;
                    e = slope[0] * slope[0] * lr * lr + slope[1] * slope[1] * lg * lg + slope[2] * slope[2] * lb * lb;
                } else {
                    int m = probes.pointsPerPixel();
                    for (int k = 0; k < m; k++) {
                        picked[k] = pick(weights, n, filled, QualityProbes.uniform(draw, k));
                        boolean seen = false;
                        for (int j = 0; j < k; j++) {
                            if (picked[j] == picked[k]) {
                                System.arraycopy(errs[j], 0, errs[k], 0, 4);
                                seen = true;
                                break;
                            }
                        }
                        if (!seen) {
                            traced += probeError(points[picked[k]], errs[k]);
                            toWritten(errs[k], v, cover);
                        }
                    }
                    double lr = 0;
                    double lg = 0;
                    double lb = 0;
                    for (int k = 0; k < m; k++) {
                        lr += errs[k][0];
                        lg += errs[k][1];
                        lb += errs[k][2];
                    }
                    secants(v, share * lr / m, share * lg / m, share * lb / m, slope);
                    lastError[0] = share * lr / m;
                    lastError[1] = share * lg / m;
                    lastError[2] = share * lb / m;
                    // Where the pixel is fully covered, each term's display slope is the secant at the
                    // pixel's error as the other draws estimate it: a slope from the same draws falls
                    // when they find a bright point (the encoding is concave) and read the error low
                    // (0.17-0.32 dB with every pixel drawn, docs/lab-notebook.md). Against empty space
                    // the written error is far from linear in the points', and the same draws' secant,
                    // clipped at white, is the one that stays bounded.
                    boolean leaveOut = cover >= FULL_COVER;
                    double self = 0;
                    double cross = 0;
                    for (int k = 0; k < m; k++) {
                        if (leaveOut) {
                            leftOutSecants(v, share, lr, lg, lb, errs[k], null, m - 1, leftOut);
                        }
                        self += weightOf(weights, picked[k], filled) * dot(errs[k], errs[k], leaveOut ? leftOut : slope);
                        for (int j = k + 1; j < m; j++) {
                            if (picked[j] != picked[k]) {
                                if (leaveOut) {
                                    leftOutSecants(v, share, lr, lg, lb, errs[k], errs[j], m - 2, leftOut);
                                }
                                cross += dot(errs[k], errs[j], leaveOut ? leftOut : slope);
                            }
                        }
                    }
                    e = self / m + cross / (m * (m - 1) / 2.0);
                }
                // The draws estimate the error of the filled points' weighted mean; the pixel's is that times their share.
                e *= share * share;
                e += quantization(v, slope, lastError);
                if (Double.isFinite(e)) {
                    // Horvitz-Thompson: a pixel drawn with chance p stands for 1/p pixels like it.
                    sum += e / chanceHere;
                    sumSquares += (e / chanceHere) * (e / chanceHere);
                }
            }
        }
        probes.record(bx, by, (long) bw * bh, drawn, traced, sum, sumSquares);
        grid = null;
    }

    /**
     * Each pixel's chance of being drawn: 0 for a pixel whose filter weighs no filled point (it has
     * no error), else the probes' rate times a weight of mean 1 over the bucket's pixels with
     * filled points: {@link QualityProbes#FLOOR} for every one, the rest in proportion to the
     * pixel's risk, the range of the display colours its filter's traced points hold (where the
     * policy stopped at a high contrast, an unrefined node's error is large). The draws follow the
     * error where it can be seen and keep a floor where it cannot (a highlight between dark
     * corners), at the cost of uniform draws.
     */
    private double[] drawChances(int bw, int bh, int x0, int y0, int shift) {
        SamplerSettings s = settings;
        double[] risk = new double[bw * bh];
        double riskSum = 0;
        int atRisk = 0;
        float cy = s.imageHeight - (y0 + 0.5f);
        for (int y = 0; y < bh; y++, cy--) {
            float cx = x0 + 0.5f;
            for (int x = 0; x < bw; x++, cx++) {
                boolean filled = false;
                float r0 = Float.MAX_VALUE;
                float g0 = Float.MAX_VALUE;
                float b0 = Float.MAX_VALUE;
                float r1 = -Float.MAX_VALUE;
                float g1 = -Float.MAX_VALUE;
                float b1 = -Float.MAX_VALUE;
                int inWindow = window(x, y, shift, cx, cy);
                for (int k = 0; k < inWindow; k++) {
                    int p = windowPoint[k];
                    if (!(windowWeight[k] > 0)) {
                        continue;
                    }
                    if (grid.state[p] != SampleGrid.SAMPLED) {
                        filled = true;
                    } else {
                        r0 = Math.min(r0, grid.displayRed[p]);
                        g0 = Math.min(g0, grid.displayGreen[p]);
                        b0 = Math.min(b0, grid.displayBlue[p]);
                        r1 = Math.max(r1, grid.displayRed[p]);
                        g1 = Math.max(g1, grid.displayGreen[p]);
                        b1 = Math.max(b1, grid.displayBlue[p]);
                    }
                }
                if (!filled) {
                    risk[x + y * bw] = -1;
                    continue;
                }
                double range = r1 >= r0 ? (r1 - r0) + (g1 - g0) + (b1 - b0) : 0;
                risk[x + y * bw] = range;
                riskSum += range;
                atRisk++;
            }
        }
        double meanRisk = atRisk == 0 ? 0 : riskSum / atRisk;
        double[] weight = new double[bw * bh];
        for (int k = 0; k < weight.length; k++) {
            if (risk[k] >= 0) {
                weight[k] = meanRisk > 0 ? QualityProbes.FLOOR + (1 - QualityProbes.FLOOR) * risk[k] / meanRisk : 1;
            }
        }
        double scale = scaleFor(weight, probes.rate(), atRisk);
        double[] chance = new double[bw * bh];
        for (int k = 0; k < chance.length; k++) {
            chance[k] = weight[k] > 0 ? Math.min(1, scale * weight[k]) : 0;
        }
        return chance;
    }

    /**
     * The scale c whose chances min(1, c w) add up to {@code rate} times the {@code atRisk}
     * weighted pixels: a chance cannot pass 1, so the draws it loses there go to the others
     * (infinite, every pixel drawn, at a rate of 1).
     */
    private static double scaleFor(double[] weight, double rate, int atRisk) {
        double wanted = rate * atRisk;
        if (wanted >= atRisk) {
            return Double.POSITIVE_INFINITY;
        }
        double lo = 0;
        double hi = rate / QualityProbes.FLOOR;
        while (chanceSum(weight, hi) < wanted) {
            hi *= 2;
        }
        for (int k = 0; k < 50; k++) {
            double mid = (lo + hi) / 2;
            if (chanceSum(weight, mid) < wanted) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return hi;
    }

    /**
     * The grid points bucket pixel (x, y) weighs, as the pixel filter visits them (within half the
     * filter's width of its centre (cx, cy), in raster units), into {@link #windowPoint} with their
     * filter weights in {@link #windowWeight}; returns how many.
     */
    private int window(int x, int y, int shift, float cx, float cy) {
        SamplerSettings s = settings;
        int fs = s.filterBorder;
        int sps = s.subpixelsPerPixel;
        int n = 0;
        for (int j = -fs, sy = y * sps + shift; j <= fs; j++, sy++) {
            for (int i = -fs, p = x * sps + shift + sy * grid.width; i <= fs; i++, p++) {
                float dx = grid.rasterX[p] - cx;
                float dy = grid.rasterY[p] - cy;
                if (Math.abs(dx) > s.filterHalfSize || Math.abs(dy) > s.filterHalfSize) {
                    continue;
                }
                windowPoint[n] = p;
                windowWeight[n++] = s.filter.get(dx, dy);
            }
        }
        return n;
    }

    private static double chanceSum(double[] weight, double scale) {
        double sum = 0;
        for (double w : weight) {
            sum += w > 0 ? Math.min(1, scale * w) : 0;
        }
        return sum;
    }

    /**
     * A point's colour and coverage error ({@link #probeError}) as the error it puts into its
     * pixel's written colour, to first order: (colour error - written colour x coverage error) /
     * coverage, {@code written} the pixel's colour over its coverage {@code cover}. A pixel with no
     * coverage keeps the colour error (it is black as written, whatever its points hold).
     */
    private static void toWritten(float[] error, double[] written, double cover) {
        if (!(cover > 0)) {
            return;
        }
        for (int c = 0; c < 3; c++) {
            error[c] = (float) ((error[c] - written[c] * error[3]) / cover);
        }
    }

    /** Point k's share of the filter's weight, from the cumulative weights. */
    private static double weightOf(float[] cumulative, int k, float total) {
        return (cumulative[k] - (k == 0 ? 0 : cumulative[k - 1])) / (double) total;
    }

    private static double dot(float[] a, float[] b, double[] slope) {
        return slope[0] * slope[0] * a[0] * b[0] + slope[1] * slope[1] * a[1] * b[1] + slope[2] * slope[2] * a[2] * b[2];
    }

    /**
     * What writing the two images in 8 bits adds to a pixel's squared error, in expectation over
     * where the rounding steps fall: a display difference of x steps of 1/255 becomes floor(x) or
     * floor(x) + 1 steps, adding f(1 - f) squared steps, f the fraction of x. An image is compared
     * as it is written (an 8-bit PNG against the full-depth one), so the estimate includes it.
     */
    private static double quantization(double[] v, double[] slope, double[] error) {
        double sum = 0;
        for (int c = 0; c < 3; c++) {
            double x = Math.abs(slope[c] * error[c]) * 255;
            if (!Double.isFinite(x) || x == 0) {
                continue;
            }
            double f = x - Math.floor(x);
            sum += f * (1 - f) / (255.0 * 255.0);
        }
        return sum;
    }

    /**
     * {@link #secants} at the pixel's error as the draws but {@code a} and {@code b} (or null)
     * estimate it: the sums {@code lr, lg, lb} less them, over the {@code rest} draws left (the
     * slope at v when none is).
     */
    private static void leftOutSecants(double[] v, double share, double lr, double lg, double lb, float[] a, float[] b,
                                       int rest, double[] out) {
        if (rest <= 0) {
            secants(v, 0, 0, 0, out);
            return;
        }
        double r = lr - a[0] - (b == null ? 0 : b[0]);
        double g = lg - a[1] - (b == null ? 0 : b[1]);
        double bl = lb - a[2] - (b == null ? 0 : b[2]);
        secants(v, share * r / rest, share * g / rest, share * bl / rest, out);
    }

    /**
     * The display encoding's slope between each channel's colour v and v plus its estimated error
     * (the secant: the encoding bends, and clips at white), or its slope at v for a tiny error.
     */
    private static void secants(double[] v, double lr, double lg, double lb, double[] out) {
        double[] l = {lr, lg, lb};
        for (int c = 0; c < 3; c++) {
            double to = Math.max(0, v[c] + l[c]);
            double d = to - v[c];
            out[c] = Math.abs(d) < 1e-6 || !Double.isFinite(d) ? slope((float) v[c])
                : (DisplayColour.encode((float) to) - DisplayColour.encode((float) v[c])) / d;
        }
    }

    /** The display encoding's slope at a linear value (its last step below white for a clipped one). */
    private static double slope(float linear) {
        float v = Float.isFinite(linear) ? Math.max(0f, Math.min(linear, 0.999f)) : 0.999f;
        float h = Math.max(1e-4f, v * 1e-2f);
        return (DisplayColour.encode(v + h) - DisplayColour.encode(v)) / h;
    }

    /** The index of the point whose cumulative weight first exceeds u times the total. */
    private static int pick(float[] cumulative, int n, float total, double u) {
        double target = u * total;
        int lo = 0;
        int hi = n - 1;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (cumulative[mid] > target) {
                hi = mid;
            } else {
                lo = mid + 1;
            }
        }
        return lo;
    }

    /**
     * The linear colour and coverage error of point i (traced minus as the policy left it: red,
     * green, blue, alpha) into {@code out}; 1 when the point had to be traced, 0 when the policy had
     * traced it (no error).
     */
    private int probeError(int i, float[] out) {
        if (grid.state[i] == SampleGrid.SAMPLED) {
            out[0] = 0;
            out[1] = 0;
            out[2] = 0;
            out[3] = 0;
            return 0;
        }
        probeScratch.copySample(grid, i, 0);
        grid.state[i] = SampleGrid.EMPTY;
        tracer.trace(grid, i);
        out[0] = grid.red[i] - probeScratch.red[0];
        out[1] = grid.green[i] - probeScratch.green[0];
        out[2] = grid.blue[i] - probeScratch.blue[0];
        out[3] = grid.alpha[i] - probeScratch.alpha[0];
        grid.copySample(probeScratch, 0, i);
        return 1;
    }

}
