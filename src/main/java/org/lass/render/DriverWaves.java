package org.lass.render;

import java.util.List;

import org.lass.learning.LearnBuckets;
import org.lass.learning.QualityTarget;
import org.lass.learning.WaveControl;
import org.lass.learning.WavePhase;
import org.lass.sampling.LassSampler;
import org.lass.sampling.QualityProbes;
import org.lass.sampling.RenderSession;
import org.lass.sampling.SamplerSettings;
import org.lass.sampling.WavePolicy;

/**
 * The wave settings of a distributed render to a quality, on the driver after its learning: each
 * wave's buckets, each wave's policy from the learning's own wave control and the probes the tasks
 * sent back, and what those probes measured; as the local render sets them.
 */
final class DriverWaves {
    /** The driver's learning run, whose session sums the probes. */
    private final LassRun run;

    DriverWaves(LassRun run) {
        this.run = run;
    }

    /**
     * Each wave's buckets by position ({@code bx + by * bucketsX}), cut as the local render cuts them;
     * one wave of every bucket when the held-out patches sent the image to full depth.
     */
    int[][] buckets() {
        SamplerSettings s = run.session().settings();
        if (run.waves() != null) {
            return WavePhase.waveBuckets(s);
        }
        int bucketsX = LearnBuckets.bucketsAlong(s.imageWidth, s.bucketSize);
        int[] all = new int[bucketsX * LearnBuckets.bucketsAlong(s.imageHeight, s.bucketSize)];
        for (int b = 0; b < all.length; b++) {
            all[b] = b;
        }
        return new int[][] {all};
    }

    /** Whether the buckets render in waves: false when the held-out patches sent the image to full depth. */
    boolean inWaves() {
        return run.waves() != null;
    }

    /** The policy of wave {@code wave}, told the probes' totals so far (once a wave, in order). */
    BucketRender.WaveSetting policy(int wave) {
        WaveControl control = run.waves();
        if (control == null) {
            return new BucketRender.WaveSetting(WavePolicy.Kind.FULL, Double.NaN);
        }
        RenderSession session = run.session();
        WavePolicy policy = control.policy(wave, session.probes().totals(), session.settings());
        return new BucketRender.WaveSetting(policy.kind(), policy.setting());
    }

    /** Takes the probes of a wave's task, in any order: the totals sum in bucket order. */
    void addProbes(List<QualityProbes.Bucket> buckets) {
        QualityProbes probes = run.session().probes();
        for (QualityProbes.Bucket b : buckets) {
            probes.add(b);
        }
    }

    /** The render's contrast threshold, as the waves' rule scales it. */
    float contrast() {
        return run.session().settings().contrast;
    }

    /** What the render chose and what the probes its tasks sent back measured of the whole image. */
    RenderResult.Quality quality() {
        return run.describeQuality();
    }
}
