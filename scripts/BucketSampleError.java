import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.util.Arrays;
import java.util.Random;
import javax.imageio.ImageIO;

/**
 * How well does a spread share of an image's 32-pixel buckets tell the whole image's PSNR (what a
 * render would learn from a first wave of buckets), or the ratio of two renders' errors measured on
 * the same buckets (a paired comparison)? Given a render A, its full-depth reference and optionally
 * a second render B of the same size, it draws one bucket at random from every run of 1/share
 * consecutive buckets (row-major), 400 times, and prints the percentiles of (subset minus whole
 * image) in dB. Run: java scripts/BucketSampleError.java SHARE A.png REF.png [B.png]
 * (docs/lab-notebook.md, 2026-12-18, "can a render match the rule's PSNR to 0.1 dB?").
 */
public class BucketSampleError {
    static final int BUCKET = 32;
    static final int TRIALS = 400;

    public static void main(String[] args) throws IOException {
        if (args.length < 3) {
            System.err.println("usage: java scripts/BucketSampleError.java SHARE A.png REF.png [B.png]");
            System.exit(2);
        }
        double share = Double.parseDouble(args[0]);
        BufferedImage ref = read(args[2]);
        double[] a = bucketErrors(read(args[1]), ref);
        double[] b = args.length > 3 ? bucketErrors(read(args[3]), ref) : null;
        double[] pixels = bucketErrors(ref, null);
        double whole = b == null ? db(sum(pixels) / sum(a)) : db(sum(a) / sum(b));
        int stride = (int) Math.round(1 / share);
        Random random = new Random(1);
        double[] departures = new double[TRIALS];
        for (int t = 0; t < TRIALS; t++) {
            double num = 0;
            double den = 0;
            for (int start = 0; start < a.length; start += stride) {
                int k = start + random.nextInt(Math.min(stride, a.length - start));
                num += b == null ? pixels[k] : a[k];
                den += b == null ? a[k] : b[k];
            }
            departures[t] = db(num / den) - whole;
        }
        Arrays.sort(departures);
        System.out.printf("%s%s: %d buckets, %s %.2f dB; a share of %.4g of the buckets departs by"
                + " 5%% %.2f, 25%% %.2f, median %.2f, 75%% %.2f, 95%% %.2f dB%n", args[1],
            b == null ? "" : " over " + args[3], a.length, b == null ? "PSNR" : "error ratio", whole, share,
            departures[TRIALS / 20], departures[TRIALS / 4], departures[TRIALS / 2], departures[3 * TRIALS / 4],
            departures[19 * TRIALS / 20]);
    }

    /** Summed squared 8-bit RGB error (peak 1) per bucket; with no reference, 3 per pixel (the peak's). */
    static double[] bucketErrors(BufferedImage image, BufferedImage ref) {
        int w = image.getWidth();
        int h = image.getHeight();
        if (ref != null && (ref.getWidth() != w || ref.getHeight() != h)) {
            throw new IllegalArgumentException("the images differ in size");
        }
        int across = (w + BUCKET - 1) / BUCKET;
        double[] errors = new double[across * ((h + BUCKET - 1) / BUCKET)];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                double e = 3;
                if (ref != null) {
                    e = 0;
                    int p = image.getRGB(x, y);
                    int q = ref.getRGB(x, y);
                    for (int shift = 0; shift < 24; shift += 8) {
                        double d = (((p >> shift) & 255) - ((q >> shift) & 255)) / 255.0;
                        e += d * d;
                    }
                }
                errors[(y / BUCKET) * across + x / BUCKET] += e;
            }
        }
        return errors;
    }

    static double db(double ratio) {
        return 10 * Math.log10(ratio);
    }

    static double sum(double[] v) {
        double s = 0;
        for (double x : v) {
            s += x;
        }
        return s;
    }

    static BufferedImage read(String path) throws IOException {
        BufferedImage image = ImageIO.read(new File(path));
        if (image == null) {
            throw new IOException(path + ": not an image");
        }
        return image;
    }
}
