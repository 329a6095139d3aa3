import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import javax.imageio.ImageIO;

/**
 * Would patches placed by what a cheap first look at the image shows set the quality match's
 * cutoff better than a lattice? Given a model's render A, the rule's render B, their full-depth
 * reference and a one-sample-per-pixel render of the scene (box filter: Sunflow's coarsest
 * samples), it splits the image into 8x8 patches, scores each by the contrast of the coarse
 * samples four pixels apart over it (a 1/16-sample-per-pixel look), and reports how the rule's
 * error spreads over the patches and over quartiles of that score, then how far the ratio of A's
 * error to B's measured on k patches lands from the whole image's (point estimate and the match's
 * 75% bootstrap bound), drawn at random or evenly from the quartiles.
 * Run: java scripts/StratifiedPatches.java A.png B.png REF.png COARSE.png
 * (docs/lab-notebook.md, 2026-12-18, "what the match's aim costs, and why more patches cannot buy it").
 */
public class StratifiedPatches {
    static final int SIDE = 8;
    static final int STRATA = 4;
    static final int TRIALS = 400;
    static final int RESAMPLES = 200;

    public static void main(String[] args) throws IOException {
        if (args.length != 4) {
            System.err.println("usage: java scripts/StratifiedPatches.java A.png B.png REF.png COARSE.png");
            System.exit(2);
        }
        BufferedImage ref = read(args[2]);
        double[] a = patchErrors(read(args[0]), ref);
        double[] b = patchErrors(read(args[1]), ref);
        double[] score = coarseContrast(read(args[3]), ref.getWidth() / SIDE, ref.getHeight() / SIDE);
        int n = a.length;
        double truth = sum(a) / sum(b);
        System.out.printf("%d patches; whole-image error ratio A/B %.4f%n", n, truth);
        Integer[] byError = order(b, true);
        double top = 0;
        for (int k = 0; k < n / 10; k++) {
            top += b[byError[k]];
        }
        System.out.printf("the tenth of the patches with most of B's error holds %.1f%% of it%n", 100 * top / sum(b));
        System.out.printf("rank correlation of the coarse score with B's error %.3f, with A's minus B's %.3f%n",
            spearman(score, b), spearman(score, difference(a, b)));
        int[] stratum = new int[n];
        Integer[] byScore = order(score, false);
        for (int r = 0; r < n; r++) {
            stratum[byScore[r]] = r * STRATA / n;
        }
        for (int s = 0; s < STRATA; s++) {
            double sa = 0;
            double sb = 0;
            for (int i = 0; i < n; i++) {
                if (stratum[i] == s) {
                    sa += a[i];
                    sb += b[i];
                }
            }
            System.out.printf("coarse-score quartile %d: %.1f%% of B's error, ratio A/B %.3f%n", s + 1,
                100 * sb / sum(b), sa / sb);
        }
        for (int k : new int[] {48, 96}) {
            draws("at random", k, a, b, null, truth);
            draws("by quartile", k, a, b, stratum, truth);
        }
    }

    /**
     * TRIALS draws of k patches (at random, or k / STRATA from each quartile): the point estimate's
     * and the 75% bound's distance from the truth (dB; above 0 the match would aim high).
     */
    static void draws(String how, int k, double[] a, double[] b, int[] stratum, double truth) {
        Random random = new Random(7);
        List<List<Integer>> strata = new ArrayList<>();
        for (int s = 0; s < STRATA; s++) {
            strata.add(new ArrayList<>());
        }
        for (int i = 0; stratum != null && i < a.length; i++) {
            strata.get(stratum[i]).add(i);
        }
        double[] point = new double[TRIALS];
        double[] bound = new double[TRIALS];
        int holds = 0;
        for (int t = 0; t < TRIALS; t++) {
            int[] pick = new int[k];
            for (int i = 0; i < k; i++) {
                List<Integer> from = stratum == null ? null : strata.get(i % STRATA);
                pick[i] = from == null ? random.nextInt(a.length) : from.get(random.nextInt(from.size()));
            }
            point[t] = db(ratio(a, b, pick) / truth);
            double[] boots = new double[RESAMPLES];
            int[] again = new int[k];
            for (int r = 0; r < RESAMPLES; r++) {
                for (int i = 0; i < k; i++) {
                    // Resampled within the draw's own design: across all, or within each quartile.
                    again[i] = stratum == null ? pick[random.nextInt(k)] : pick[random.nextInt(k / STRATA) * STRATA + i % STRATA];
                }
                boots[r] = ratio(a, b, again);
            }
            Arrays.sort(boots);
            double q = boots[(int) (0.75 * RESAMPLES)];
            holds += q >= truth ? 1 : 0;
            bound[t] = db(q / truth);
        }
        Arrays.sort(point);
        Arrays.sort(bound);
        System.out.printf("%3d patches %-11s: point estimate 10%% %+.2f, 50%% %+.2f, 90%% %+.2f dB;"
            + " 75%% bound 50%% %+.2f dB, holds %.0f%%%n", k, how, point[TRIALS / 10], point[TRIALS / 2],
            point[TRIALS * 9 / 10], bound[TRIALS / 2], 100.0 * holds / TRIALS);
    }

    static double ratio(double[] a, double[] b, int[] pick) {
        double sa = 0;
        double sb = 0;
        for (int i : pick) {
            sa += a[i];
            sb += b[i];
        }
        return sb > 0 ? sa / sb : Double.POSITIVE_INFINITY;
    }

    static BufferedImage read(String file) throws IOException {
        BufferedImage image = ImageIO.read(new File(file));
        if (image == null) {
            throw new IOException("not an image: " + file);
        }
        return image;
    }

    static double channel(BufferedImage image, int x, int y, int shift) {
        return ((image.getRGB(x, y) >> shift) & 255) / 255.0;
    }

    /** Summed squared display error (RGB, in [0, 1]) of each whole patch. */
    static double[] patchErrors(BufferedImage test, BufferedImage ref) {
        if (test.getWidth() != ref.getWidth() || test.getHeight() != ref.getHeight()) {
            throw new IllegalArgumentException("the images differ in size");
        }
        int w = ref.getWidth() / SIDE;
        int h = ref.getHeight() / SIDE;
        double[] e = new double[w * h];
        for (int y = 0; y < h * SIDE; y++) {
            for (int x = 0; x < w * SIDE; x++) {
                for (int s = 0; s < 24; s += 8) {
                    double d = channel(test, x, y, s) - channel(ref, x, y, s);
                    e[x / SIDE + (y / SIDE) * w] += d * d;
                }
            }
        }
        return e;
    }

    /** Each patch's summed absolute RGB difference of coarse samples four pixels apart, over it and a 4-pixel margin. */
    static double[] coarseContrast(BufferedImage coarse, int w, int h) {
        double[] score = new double[w * h];
        for (int py = 0; py < h; py++) {
            for (int px = 0; px < w; px++) {
                double c = 0;
                for (int y = py * SIDE - 4; y <= py * SIDE + SIDE; y += 4) {
                    for (int x = px * SIDE - 4; x <= px * SIDE + SIDE; x += 4) {
                        if (x < 0 || y < 0 || x + 4 >= coarse.getWidth() || y + 4 >= coarse.getHeight()) {
                            continue;
                        }
                        for (int s = 0; s < 24; s += 8) {
                            c += Math.abs(channel(coarse, x, y, s) - channel(coarse, x + 4, y, s))
                                + Math.abs(channel(coarse, x, y, s) - channel(coarse, x, y + 4, s));
                        }
                    }
                }
                score[px + py * w] = c;
            }
        }
        return score;
    }

    static Integer[] order(double[] v, boolean descending) {
        Integer[] o = new Integer[v.length];
        for (int i = 0; i < o.length; i++) {
            o[i] = i;
        }
        Arrays.sort(o, (x, y) -> descending ? Double.compare(v[y], v[x]) : Double.compare(v[x], v[y]));
        return o;
    }

    static double spearman(double[] a, double[] b) {
        double[] ra = ranks(a);
        double[] rb = ranks(b);
        double m = (a.length - 1) / 2.0;
        double ab = 0;
        double aa = 0;
        double bb = 0;
        for (int i = 0; i < a.length; i++) {
            ab += (ra[i] - m) * (rb[i] - m);
            aa += (ra[i] - m) * (ra[i] - m);
            bb += (rb[i] - m) * (rb[i] - m);
        }
        return ab / Math.sqrt(aa * bb);
    }

    static double[] ranks(double[] v) {
        Integer[] o = order(v, false);
        double[] r = new double[v.length];
        for (int i = 0; i < o.length; i++) {
            r[o[i]] = i;
        }
        return r;
    }

    static double[] difference(double[] a, double[] b) {
        double[] d = new double[a.length];
        for (int i = 0; i < d.length; i++) {
            d[i] = a[i] - b[i];
        }
        return d;
    }

    static double sum(double[] v) {
        return Arrays.stream(v).sum();
    }

    static double db(double ratio) {
        return 10 * Math.log10(ratio);
    }
}
