package org.lass.learning;

import org.lass.sampling.QualityProbes;
import org.lass.sampling.SamplerSettings;
import org.lass.sampling.WavePolicy;
/**
 * Sets the policy of a render's buckets wave by wave from what the buckets already rendered
 * measured of their own error ({@link QualityProbes}): the buckets come in {@link #WAVES} waves,
 * each a spread subset of the image, and before each the control is told the probes' totals so
 * far. A render to a quality the user names ({@code --quality}) uses it to correct the patches'
 * prediction of its error with what the image itself shows.
 */
public interface WaveControl {
    /**
     * Shares of the buckets in each wave. The first waves are small, so a family the patches misjudge
     * costs little; the last are small too, because a wave's own error departs from its prediction by
     * about a decibel (its buckets are a sample of the image), and what the last wave departs by is
     * never corrected: it moves the image by that wave's share.
     */
    double[] WAVES = {0.125, 0.125, 0.25, 0.25, 0.125, 0.0625, 0.0625};

    /**
     * The policy of wave {@code wave}.
     *
     * @param soFar the probes' totals over the buckets rendered so far (empty before the first wave;
     *     its pixels are those of the buckets rendered, so the image's others are still to come)
     * @return the wave's policy, with its kind and setting (what a distributed render's tasks are sent)
     */
    WavePolicy policy(int wave, QualityProbes.Totals soFar, SamplerSettings settings);

    /**
     * The buckets 0 .. n-1 in a spread order (bit-reversed indices): every prefix covers the image,
     * so each wave is a sample of the whole of it.
     */
    static int[] spreadOrder(int n) {
        int bits = 32 - Integer.numberOfLeadingZeros(Math.max(1, n - 1));
        int[] order = new int[n];
        int k = 0;
        for (int i = 0; i < 1 << bits && k < n; i++) {
            int r = Integer.reverse(i) >>> (32 - bits);
            if (bits == 0) {
                r = i;
            }
            if (r < n) {
                order[k++] = r;
            }
        }
        return order;
    }

    /**
     * The waves of {@code n} buckets: for each of {@link #WAVES}, its buckets' indices into the bucket
     * order ({@link #spreadOrder}, cut at {@link #waveStarts}; a wave may be empty).
     */
    static int[][] waves(int n) {
        int[] order = spreadOrder(n);
        int[] starts = waveStarts(n);
        int[][] waves = new int[WAVES.length][];
        for (int w = 0; w < WAVES.length; w++) {
            waves[w] = java.util.Arrays.copyOfRange(order, starts[w], starts[w + 1]);
        }
        return waves;
    }

    /** Where each wave starts in the spread order of {@code n} buckets, and n at the end. */
    static int[] waveStarts(int n) {
        int[] starts = new int[WAVES.length + 1];
        double cumulative = 0;
        for (int w = 0; w < WAVES.length; w++) {
            starts[w] = (int) Math.round(cumulative * n);
            cumulative += WAVES[w];
        }
        starts[WAVES.length] = n;
        return starts;
    }
}
