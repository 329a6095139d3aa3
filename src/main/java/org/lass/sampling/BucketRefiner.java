package org.lass.sampling;

import java.util.List;
import org.lass.grid.DisplayColour;
import org.lass.grid.SampleGrid;
import org.sunflow.core.Display;
import org.sunflow.core.IntersectionState;
import org.sunflow.core.Scene;

/**
 * One render thread's bucket work, in Sunflow's steps: a bucket's grid laid out and traced
 * ({@link GridTracer}), its nodes refined as the policy decides ({@link NodeRefiner}), its pixels
 * filtered and shown ({@link PixelFilter}), and its grid handed to the observers. Also traces a
 * learning patch, and replays a recorded bucket with the policy to measure its error. A policy
 * that decides as Sunflow's does gives Sunflow's bits.
 */
final class BucketRefiner {
    private final SamplerSettings settings;
    private final RefinePolicy policy;
    private final RenderCounters counters;
    private final int[] samplesPerPixel;
    private final FullDepthStore replay;
    private final GridTracer tracer;
    private final NodeRefiner nodes;
    private final PixelFilter pixels;
    private long replaySamples;
    private PatchSamples patches;
    private QualityProbes probes;
    private PixelProbe probe;

    BucketRefiner(SamplerSettings settings, Scene scene, RefinePolicy policy, int[] samplesPerPixel,
                  FullDepthStore replay) {
        this.settings = settings;
        this.policy = policy;
        this.samplesPerPixel = samplesPerPixel;
        this.replay = replay;
        this.counters = new RenderCounters(settings.levelOf(settings.maxStep), settings.decisionLevels());
        this.tracer = new GridTracer(settings, scene);
        this.nodes = new NodeRefiner(settings, policy, tracer, counters);
        this.pixels = new PixelFilter(settings);
    }

    RenderCounters counters() {
        return counters;
    }

    /**
     * The samples the last {@link #replayError} took inside the node window: for a patch, what the
     * policy takes there, without the margin's coarse points a context policy takes first.
     */
    long replaySamples() {
        return replaySamples;
    }

    /** Buckets take the samples of these patches instead of tracing them (a render that learned). */
    BucketRefiner reusing(PatchSamples traced) {
        this.patches = traced;
        return this;
    }

    /** Buckets measure their error against full depth at the probes' points (a render that states its quality). */
    BucketRefiner probing(QualityProbes probes) {
        this.probes = probes;
        return this;
    }

    IntersectionState intersectionState() {
        return tracer.intersectionState();
    }

    /** Renders bucket (bx, by), shows it on the display and hands its grid to the observers. */
    void renderBucket(Display display, int bx, int by, int sequence, int threadId,
                      Iterable<BucketObserver> observers) throws Exception {
        SamplerSettings s = settings;
        int x0 = bx * s.bucketSize;
        int y0 = by * s.bucketSize;
        int bw = Math.min(s.bucketSize, s.imageWidth - x0);
        int bh = Math.min(s.bucketSize, s.imageHeight - y0);
        display.imagePrepare(x0, y0, bw, bh, threadId);

        int border = s.filterBorder;
        int sps = s.subpixelsPerPixel;
        int gw = bw * sps + border * 2;
        int gh = bh * sps + border * 2;
        // Round up to whole coarsest nodes, plus the closing row and column of corners.
        gw = (gw + (s.maxStep - 1)) & ~(s.maxStep - 1);
        gh = (gh + (s.maxStep - 1)) & ~(s.maxStep - 1);
        if (s.maxStep > 1) {
            gw++;
            gh++;
        }
        int sx0 = x0 * sps - border;
        int sy0 = y0 * sps - border;
        SampleGrid grid = tracer.layout(gw, gh, sx0, sy0);
        SampleGrid fullDepth = null;
        if (replay != null) {
            fullDepth = replay.get(x0, y0);
            if (fullDepth == null || fullDepth.width != gw || fullDepth.height != gh) {
                throw new IllegalStateException("the full-depth store does not match this render (bucket at "
                    + x0 + "," + y0 + ")");
            }
        } else if (policy.needsFullDepth()) {
            fullDepth = tracer.layout(gw, gh, sx0, sy0);
            for (int i = 0; i < fullDepth.size(); i++) {
                tracer.trace(fullDepth, i);
            }
            counters.fullDepthSamples += fullDepth.size();
        }
        List<PatchSamples.Known> known = patches == null ? null : patches.of(bx, by);
        nodes.decide(grid, fullDepth, known, 0, 0, gw - 1, gh - 1);
        if (known != null) {
            patches.release(bx, by);
        }
        if (probes != null) {
            if (probe == null) {
                probe = new PixelProbe(settings, probes, tracer);
            }
            probe.measure(grid, bx, by, bw, bh, border);
        }
        counters.buckets++;
        BucketGeometry geometry = new BucketGeometry(x0, y0, bw, bh, gw, gh, border, s);
        for (BucketObserver o : observers) {
            o.bucketDone(sequence, geometry, grid);
        }
        if (samplesPerPixel != null) {
            pixels.countSamples(grid, x0, y0, bw, bh, border, samplesPerPixel);
        }
        pixels.show(display, grid, x0, y0, bw, bh);
    }

    /**
     * Traces a learning patch: its grid's coarse points everywhere (the margin's context) and
     * every point of its node window (full depth); returns the grid. Counts the samples, shows
     * nothing.
     */
    SampleGrid tracePatch(Patch patch) {
        BucketGeometry g = patch.geometry();
        SamplerSettings s = settings;
        SampleGrid traced = tracer.layout(g.gridWidth(), g.gridHeight(), patch.originX(), patch.originY());
        for (int y = 0; y < traced.height; y++) {
            for (int x = 0; x < traced.width; x++) {
                boolean coarse = x % s.maxStep == 0 && y % s.maxStep == 0;
                boolean inWindow = x >= g.windowX0() && x <= g.windowX1() && y >= g.windowY0() && y <= g.windowY1();
                if (coarse || inWindow) {
                    int i = traced.index(x, y);
                    tracer.trace(traced, i);
                    counters.sampleTaken(traced, i);
                }
            }
        }
        return traced;
    }

    /**
     * Decides a recorded full-depth bucket again with this refiner's policy, tracing nothing, and
     * returns the summed squared difference of its filtered pixels from the full-depth ones as they
     * are written (display colour of colour over coverage: what an image's PSNR measures), all three
     * channels. The samples the
     * policy took are added to {@link #counters()}, those inside the node window kept for
     * {@link #replaySamples()}; no pixel is shown or counted per pixel.
     * {@code fullPixels[0]} caches the full-depth pixels (display colour) between replays.
     */
    double replayError(SampleGrid full, BucketGeometry bucket, float[][] fullPixels) {
        int gw = bucket.gridWidth();
        int gh = bucket.gridHeight();
        if (full.width != gw || full.height != gh || bucket.firstUnsampledInWindow(full) >= 0) {
            throw new IllegalArgumentException("a replay needs the bucket's full-depth grid");
        }
        SampleGrid grid = tracer.layout(gw, gh, full.originX, full.originY);
        nodes.decide(grid, full, null, bucket.windowX0(), bucket.windowY0(), bucket.windowX1(), bucket.windowY1());
        long inWindow = 0;
        for (int y = bucket.windowY0(); y <= bucket.windowY1(); y++) {
            for (int x = bucket.windowX0(), i = grid.index(x, y); x <= bucket.windowX1(); x++, i++) {
                inWindow += grid.isSampled(i) ? 1 : 0;
            }
        }
        replaySamples = inWindow;
        float[] mine = pixels.pixels(grid, bucket.x0(), bucket.y0(), bucket.width(), bucket.height(), bucket.border());
        float[] best;
        synchronized (fullPixels) {
            if (fullPixels[0] == null) {
                float[] p = pixels.pixels(full, bucket.x0(), bucket.y0(), bucket.width(), bucket.height(), bucket.border());
                float[] encoded = new float[p.length / 4 * 3];
                for (int i = 0; i < encoded.length; i++) {
                    encoded[i] = DisplayColour.encodeFast(PixelFilter.written(p, i / 3, i % 3));
                }
                fullPixels[0] = encoded;
            }
            best = fullPixels[0];
        }
        double sum = 0;
        for (int i = 0; i < best.length; i += 3) {
            double e = 0;
            for (int c = 0; c < 3; c++) {
                double d = DisplayColour.encodeFast(PixelFilter.written(mine, i / 3, c)) - best[i + c];
                e += d * d;
            }
            if (Double.isFinite(e)) {
                sum += e;
            }
        }
        return sum;
    }
}
