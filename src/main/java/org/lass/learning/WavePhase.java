package org.lass.learning;

import org.lass.sampling.BucketPhases;
import org.lass.sampling.LassSampler;
import org.lass.sampling.PatchSamples;
import org.lass.sampling.PhaseStats;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.RenderSession;
import org.lass.sampling.SamplerSettings;

/**
 * The buckets of a render to a quality in {@link WaveControl#WAVES} waves of a spread order, each
 * with the policy the control sets from the probes' totals of the waves before it. The totals are
 * summed in bucket order, so the policies, and the image, do not depend on the threads; {@link
 * #waveBuckets} cuts the same waves by position for a distributed render's driver.
 */
public final class WavePhase {
    private WavePhase() {
    }

    /** Renders the waves after the learning's patches; returns the first failure, or null. */
    static Throwable render(WaveControl control, PhaseStats patches, long learnNanos, BucketPhases phases,
                            PatchSamples traced) {
        RenderSession session = phases.session();
        int[][] waves = WaveControl.waves(phases.buckets());
        PhaseStats done = null;
        long controlNanos = 0;
        for (int w = 0; w < waves.length; w++) {
            int[] wave = waves[w];
            if (wave.length == 0) {
                continue;
            }
            long c0 = System.nanoTime();
            PolicyFactory policy;
            try {
                policy = control.policy(w, session.probes().totals(), phases.settings());
            } catch (RuntimeException e) {
                session.learned(patches, learnNanos, done);
                return e;
            }
            controlNanos += System.nanoTime() - c0;
            BucketPhases.PhaseResult r = phases.runPhase(wave, policy, traced);
            done = done == null ? r.stats() : done.plus(r.stats());
            if (r.failure() != null || phases.stopped()) {
                session.learned(patches, learnNanos + controlNanos, done);
                return r.failure();
            }
        }
        session.learned(patches, learnNanos + controlNanos, done);
        return null;
    }

    /**
     * The waves of a render to a quality as {@link #render} cuts them, each wave's buckets by
     * position ({@code bx + by * bucketsX}, in the wave's order): what a distributed render's driver
     * hands its tasks, wave by wave.
     */
    public static int[][] waveBuckets(SamplerSettings s) {
        int bucketsX = (s.imageWidth + s.bucketSize - 1) / s.bucketSize;
        int[] coords = LassSampler.bucketOrder(s);
        int[][] waves = WaveControl.waves(coords.length / 2);
        int[][] positions = new int[waves.length][];
        for (int w = 0; w < waves.length; w++) {
            positions[w] = new int[waves[w].length];
            for (int i = 0; i < waves[w].length; i++) {
                int b = waves[w][i];
                positions[w][i] = coords[2 * b] + coords[2 * b + 1] * bucketsX;
            }
        }
        return positions;
    }
}
