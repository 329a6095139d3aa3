package org.lass.sampling;

import java.util.TreeMap;

/**
 * Measures a render's error against full depth over the whole image while it renders, so that
 * what lass says of an image's quality is not extrapolated from a few patches. In every bucket,
 * after the policy has decided, a seeded hash of each pixel's position draws a share of the pixels
 * whose filter weighs a filled point (the others have no error), each with its own chance: more
 * where the policy stopped at a high contrast ({@link PixelProbe}); for each, a few of its filled
 * points are drawn by weight, traced, compared with their filled colour and coverage and put back
 * (the image is the one the policy gives; points the policy traced have no error).
 *
 * <p>A pixel is the weighted mean of its points, so its linear error is the weighted mean of
 * theirs and its squared error a sum over pairs of points. The products of two drawn points'
 * errors (distinct points) and each drawn point's weight times its own squared error (a point with
 * itself) have that sum as expectation; the display colour is reached through the encoding's
 * slope at the pixel's colour. Each drawn pixel's estimate over its chance (Horvitz-Thompson)
 * sums to the image's squared error, and the draws are independent, so the sum has a normal
 * interval whose variance the squared terms bound ({@link #estimate}).
 *
 * <p>Totals are summed in bucket order, so they do not depend on the threads.
 */
public final class QualityProbes {
    private final double rate;
    /** The renders' salt of the pixels' keys. */
    static final long SALT = 0x6C617373L;
    private final long salt;
    private final TreeMap<Long, long[]> counts = new TreeMap<>();
    private final TreeMap<Long, double[]> errors = new TreeMap<>();

    /** Fewest pixels drawn over an image by {@link #forImage}: at most {@link #POINTS} samples each. */
    public static final long DRAWS = 8_192;
    /**
     * Least share of the pixels drawn: an image's error sits in few pixels, and a mean over a small
     * share of them falls short of it more often than not (the larger the image, the more so).
     */
    public static final double SHARE = 0.0625;

    /** Probes drawing {@link #SHARE} of an image's pixels, at least {@link #DRAWS} (all of a small image). */
    public static QualityProbes forImage(SamplerSettings s) {
        double pixels = (double) s.imageWidth * s.imageHeight;
        return new QualityProbes(Math.min(1, Math.max(SHARE, DRAWS / pixels)), POINTS);
    }

    /**
     * Filled points traced per drawn pixel. A pixel's error often sits in one or two of its points,
     * which few draws miss more often than not: the estimate is unbiased but skewed, and reads
     * optimistic (on a test scene +0.47 dB with 2 points a pixel, +0.21 with 4, within 0.2 with 8).
     * Eight points on half the pixels trace what four on all of them did, and land more renders on
     * their target (docs/results/quality.md).
     */
    public static final int POINTS = 8;

    private final int pointsPerPixel;

    /**
     * @param rate the share of pixels drawn, in (0, 1]
     * @param pointsPerPixel filled points drawn per drawn pixel (at least 2), or 0 for all of them
     *     (the pixel's error exactly, at a dear price: for tests)
     */
    public QualityProbes(double rate, int pointsPerPixel) {
        this(rate, pointsPerPixel, SALT);
    }

    /**
     * Probes whose draws are keyed by {@code salt}: another salt draws other pixels and points of the
     * same image, for measuring the estimate's spread over its draws (every render uses {@link #SALT}).
     */
    QualityProbes(double rate, int pointsPerPixel, long salt) {
        if (!(rate > 0 && rate <= 1)) {
            throw new IllegalArgumentException("a probe rate must be in (0, 1], got " + rate);
        }
        if (pointsPerPixel == 1 || pointsPerPixel < 0) {
            throw new IllegalArgumentException("probes need 0 (all) or at least 2 points a pixel, got " + pointsPerPixel);
        }
        this.rate = rate;
        this.pointsPerPixel = pointsPerPixel;
        this.salt = salt;
    }

    public int pointsPerPixel() {
        return pointsPerPixel;
    }

    /** The share of the pixels with filled points drawn, on average over a bucket. */
    double rate() {
        return rate;
    }

    /**
     * Share of the draws every pixel with filled points keeps whatever its risk ({@link
     * PixelProbe}): the rest go where the policy stopped at a high contrast. Half keeps the
     * estimate's variance within twice the uniform draws' where the risk says nothing.
     */
    static final double FLOOR = 0.5;

    /** Pixel (x, y)'s key: its draw ({@link #uniform(long)} below its chance) and its points are drawn from it. */
    long key(int x, int y) {
        return mix(((long) x << 32) ^ (y & 0xffffffffL) ^ salt);
    }

    /** The uniform number in [0, 1) a pixel's key draws it with. */
    static double uniform(long key) {
        return (key >>> 11) * 0x1.0p-53;
    }

    /** Uniform number k in [0, 1) of a drawn pixel's key. */
    static double uniform(long key, int k) {
        return (mix(key + 0x9E3779B97F4A7C15L * (k + 1)) >>> 11) * 0x1.0p-53;
    }

    private static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xbf58476d1ce4e5b9L;
        z = (z ^ (z >>> 27)) * 0x94d049bb133111ebL;
        return z ^ (z >>> 31);
    }

    /**
     * One bucket's probes.
     *
     * @param points its pixels
     * @param drawn those drawn
     * @param traced the samples traced to measure them
     * @param squaredError the drawn pixels' estimated squared display-referred errors (RGB summed),
     *     each over its chance of being drawn: an estimate of the bucket's summed squared error
     * @param squaredErrorSquared the sum of those terms squared (for the variance)
     */
    void record(int bx, int by, long points, long drawn, long traced, double squaredError, double squaredErrorSquared) {
        long key = ((long) by << 32) | bx;
        synchronized (counts) {
            counts.put(key, new long[] {points, drawn, traced});
            errors.put(key, new double[] {squaredError, squaredErrorSquared});
        }
    }

    /**
     * One bucket's probes as {@link #record} took them: what a distributed render's task sends back,
     * for the driver to {@link #add} in its own probes.
     *
     * @param bucketX the bucket's column
     * @param bucketY the bucket's row
     */
    public record Bucket(int bucketX, int bucketY, long points, long drawn, long traced, double squaredError,
                         double squaredErrorSquared) implements java.io.Serializable {
        private static final long serialVersionUID = 1L;
    }

    /** Every bucket's probes so far, in bucket order (row by row). */
    public java.util.List<Bucket> buckets() {
        java.util.List<Bucket> out = new java.util.ArrayList<>();
        synchronized (counts) {
            for (long key : counts.keySet()) {
                long[] c = counts.get(key);
                double[] e = errors.get(key);
                out.add(new Bucket((int) key, (int) (key >>> 32), c[0], c[1], c[2], e[0], e[1]));
            }
        }
        return out;
    }

    /**
     * Takes a bucket's probes measured elsewhere (a task of a distributed render) as if this render
     * had measured them: {@link #totals} sums them in bucket order with the rest, whatever order they
     * arrive in, so the totals equal those of a render that measured every bucket itself.
     */
    public void add(Bucket b) {
        record(b.bucketX(), b.bucketY(), b.points(), b.drawn(), b.traced(), b.squaredError(), b.squaredErrorSquared());
    }

    /**
     * What the probes measured over the buckets rendered so far.
     *
     * @param points the pixels of those buckets
     * @param drawn the pixels drawn
     * @param traced the samples traced (the probes' cost)
     * @param meanError the mean squared error of a pixel of those buckets (RGB summed)
     * @param meanErrorSe its standard error
     */
    public record Totals(long buckets, long points, long drawn, long traced, double meanError, double meanErrorSe) {
    }

    public Totals totals() {
        long points = 0;
        long drawn = 0;
        long traced = 0;
        double sum = 0;
        double sumSquares = 0;
        int buckets;
        synchronized (counts) {
            buckets = counts.size();
            for (long key : counts.keySet()) {
                long[] c = counts.get(key);
                double[] e = errors.get(key);
                points += c[0];
                drawn += c[1];
                traced += c[2];
                sum += e[0];
                sumSquares += e[1];
            }
        }
        // Horvitz-Thompson over the pixels, each drawn with its own chance: the weighted sum over
        // the pixels is the squared error's total; the sum of the weighted terms squared bounds its
        // variance from above (it also holds the spread of each pixel's own estimate).
        double mean = points == 0 ? 0 : sum / points;
        return new Totals(buckets, points, drawn, traced, mean, points == 0 ? 0 : Math.sqrt(sumSquares) / points);
    }

    /**
     * A whole-image estimate: PSNR (peak 1) of the image against its full-depth render.
     *
     * @param psnr the point estimate
     * @param lowerPsnr the PSNR the image meets with {@code confidence}
     * @param upperPsnr the PSNR it stays under with {@code confidence}
     * @param probes pixels drawn
     */
    public record Estimate(double psnr, double lowerPsnr, double upperPsnr, double confidence, long probes) {
    }

    /**
     * The image's PSNR from the probes' totals: the weighted sum of the drawn pixels' error
     * products over the pixels is the mean squared error of a pixel (RGB summed); its interval is
     * the normal one of that sum of independent draws.
     */
    public static Estimate estimate(Totals totals, double confidence) {
        if (!(confidence >= 0.5 && confidence < 1)) {
            throw new IllegalArgumentException("a confidence must be in [0.5, 1), got " + confidence);
        }
        double z = normalQuantile(confidence);
        double mean = Math.max(0, totals.meanError());
        double high = mean + z * totals.meanErrorSe();
        double low = Math.max(0, mean - z * totals.meanErrorSe());
        return new Estimate(psnr(mean / 3), psnr(high / 3), psnr(low / 3), confidence, totals.drawn());
    }

    /** The standard normal quantile at p in [0.5, 1), by bisection on the error function's series. */
    static double normalQuantile(double p) {
        double lo = 0;
        double hi = 10;
        for (int k = 0; k < 60; k++) {
            double mid = (lo + hi) / 2;
            if (normalCdf(mid) < p) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return (lo + hi) / 2;
    }

    /** The standard normal distribution function (Abramowitz and Stegun 26.2.17, error below 1e-7). */
    static double normalCdf(double x) {
        double t = 1 / (1 + 0.2316419 * Math.abs(x));
        double poly = t * (0.319381530 + t * (-0.356563782 + t * (1.781477937 + t * (-1.821255978 + t * 1.330274429))));
        double tail = Math.exp(-x * x / 2) / Math.sqrt(2 * Math.PI) * poly;
        return x >= 0 ? 1 - tail : tail;
    }

    /** PSNR (peak 1) of a per-channel mean squared error; infinite for none. */
    static double psnr(double mse) {
        return mse <= 0 ? Double.POSITIVE_INFINITY : 10 * Math.log10(1 / mse);
    }
}
