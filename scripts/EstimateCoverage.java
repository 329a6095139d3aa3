import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.util.Arrays;
import java.util.Random;
import javax.imageio.ImageIO;

/**
 * How honest is a bootstrap over 8x8-pixel patches about a whole image's error? Given a render
 * and its full-depth reference (PNGs of one size), it draws k random patches many times and
 * reports how often the bootstrap's bound at 90% holds on the whole image, and how far (dB) it
 * lands from the truth. With a second render B, the same for the ratio of A's error to B's at
 * 75% (what the quality match bounds). Run: java scripts/EstimateCoverage.java A.png REF.png [B.png]
 * (docs/lab-notebook.md, 2026-12-17, "can a render promise its PSNR").
 */
public class EstimateCoverage {
    static final int[] PATCHES = {16, 48, 96, 192};
    static final int TRIALS = 400;
    static final int RESAMPLES = 400;

    public static void main(String[] args) throws IOException {
        if (args.length < 2) {
            System.err.println("usage: java scripts/EstimateCoverage.java A.png REF.png [B.png]");
            System.exit(2);
        }
        BufferedImage ref = read(args[1]);
        double[] a = patchErrors(read(args[0]), ref);
        double[] b = args.length > 2 ? patchErrors(read(args[2]), ref) : null;
        double truth = b == null ? mean(a) : sum(a) / sum(b);
        StringBuilder out = new StringBuilder(String.format("%s: %s %.4g", args[0], b == null ? "mean patch error"
            : "error ratio to " + args[2], truth));
        double q = b == null ? 0.9 : 0.75;
        for (int k : PATCHES) {
            Random draw = new Random(11);
            int held = 0;
            double[] gap = new double[TRIALS];
            for (int t = 0; t < TRIALS; t++) {
                int[] pick = new int[k];
                for (int i = 0; i < k; i++) {
                    pick[i] = draw.nextInt(a.length);
                }
                double[] boots = new double[RESAMPLES];
                Random resample = new Random(5);
                for (int r = 0; r < RESAMPLES; r++) {
                    double sa = 0;
                    double sb = 0;
                    for (int i = 0; i < k; i++) {
                        int j = pick[resample.nextInt(k)];
                        sa += a[j];
                        sb += b == null ? 1 : b[j];
                    }
                    boots[r] = sb > 0 ? sa / sb : Double.POSITIVE_INFINITY;
                }
                Arrays.sort(boots);
                double bound = boots[(int) (q * RESAMPLES)];
                held += bound >= truth ? 1 : 0;
                gap[t] = 10 * Math.log10(bound / truth);
            }
            Arrays.sort(gap);
            out.append(String.format("%n  %3d patches: the %.0f%% bound holds %.0f%% of the time; bound/truth 10%% %.2f, 50%% %.2f, 90%% %.2f dB",
                k, 100 * q, 100.0 * held / TRIALS, gap[TRIALS / 10], gap[TRIALS / 2], gap[TRIALS * 9 / 10]));
        }
        System.out.println(out);
    }

    static BufferedImage read(String file) throws IOException {
        BufferedImage image = ImageIO.read(new File(file));
        if (image == null) {
            throw new IOException("not an image: " + file);
        }
        return image;
    }

    /** Summed squared display error (RGB, in [0, 1]) of each whole 8x8 patch. */
    static double[] patchErrors(BufferedImage test, BufferedImage ref) {
        int w = ref.getWidth() / 8;
        int h = ref.getHeight() / 8;
        if (test.getWidth() != ref.getWidth() || test.getHeight() != ref.getHeight()) {
            throw new IllegalArgumentException("the images differ in size");
        }
        double[] e = new double[w * h];
        for (int y = 0; y < h * 8; y++) {
            for (int x = 0; x < w * 8; x++) {
                int p = test.getRGB(x, y);
                int r = ref.getRGB(x, y);
                for (int s = 0; s < 24; s += 8) {
                    double d = (((p >> s) & 255) - ((r >> s) & 255)) / 255.0;
                    e[x / 8 + (y / 8) * w] += d * d;
                }
            }
        }
        return e;
    }

    static double sum(double[] v) {
        return Arrays.stream(v).sum();
    }

    static double mean(double[] v) {
        return sum(v) / v.length;
    }
}
