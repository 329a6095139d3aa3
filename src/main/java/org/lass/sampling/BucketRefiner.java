package org.lass.sampling;

import org.lass.grid.DisplayColour;
import org.lass.grid.Node;
import org.lass.grid.SampleGrid;
import org.sunflow.core.Display;
import org.sunflow.core.IntersectionState;
import org.sunflow.core.Scene;
import org.sunflow.core.ShadingState;
import org.sunflow.image.Color;
import org.sunflow.math.QMC;
import org.sunflow.math.Vector3;

/**
 * Renders buckets for one thread: lays out the bucket's grid of subpixel corners, refines its
 * nodes as the policy decides, fills unrefined nodes bilinearly and filters subpixels into pixels.
 * Positions, QMC indices, jitter, traversal order and float arithmetic follow Sunflow's bucket
 * sampler, so a policy that decides as Sunflow's does gives the same bits.
 */
final class BucketRefiner {
    private final SamplerSettings settings;
    private final Scene scene;
    private final RefinePolicy policy;
    private final RenderCounters counters;
    private final int[] samplesPerPixel;
    private final IntersectionState istate = new IntersectionState();
    private final Node node = new Node();
    private final int topLevel;
    private final boolean context;
    private final FullDepthStore replay;
    private static final int TIMING_STRIDE = 16;
    private SampleGrid grid;
    private SampleGrid fullDepth;
    private long decisions;
    private PatchSamples patches;
    private long replaySamples;
    private QualityProbes probes;
    private PixelProbe probe;
    /** The current bucket's traced patches, or null. */
    private java.util.List<PatchSamples.Known> known;

    BucketRefiner(SamplerSettings settings, Scene scene, RefinePolicy policy, int[] samplesPerPixel,
                  FullDepthStore replay) {
        this.settings = settings;
        this.replay = replay;
        this.scene = scene;
        this.policy = policy;
        this.samplesPerPixel = samplesPerPixel;
        this.topLevel = settings.levelOf(settings.maxStep);
        this.counters = new RenderCounters(topLevel, settings.decisionLevels());
        this.context = policy.wantsContext();
        node.topStep(settings.maxStep);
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
        return istate;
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
        grid = layout(gw, gh, sx0, sy0);
        fullDepth = null;
        if (replay != null) {
            fullDepth = replay.get(x0, y0);
            if (fullDepth == null || fullDepth.width != gw || fullDepth.height != gh) {
                throw new IllegalStateException("the full-depth store does not match this render (bucket at "
                    + x0 + "," + y0 + ")");
            }
        } else if (policy.needsFullDepth()) {
            fullDepth = layout(gw, gh, sx0, sy0);
            for (int i = 0; i < fullDepth.size(); i++) {
                trace(fullDepth, i);
            }
            counters.fullDepthSamples += fullDepth.size();
        }
        known = patches == null ? null : patches.of(bx, by);
        decideWindow(gw, gh, 0, 0, gw - 1, gh - 1);
        if (known != null) {
            takeAllKnown();
            patches.release(bx, by);
            known = null;
        }
        if (probes != null) {
            if (probe == null) {
                probe = new PixelProbe(settings, probes, this::trace);
            }
            probe.measure(grid, bx, by, bw, bh, border);
        }
        counters.buckets++;
        BucketGeometry geometry = new BucketGeometry(x0, y0, bw, bh, gw, gh, border, s);
        for (BucketObserver o : observers) {
            o.bucketDone(sequence, geometry, grid);
        }
        countSamplesPerPixel(x0, y0, bw, bh, border);
        filter(display, x0, y0, bw, bh);
        grid = null;
        fullDepth = null;
    }

    /**
     * Takes the grid's samples and fills the rest as the policy decides, node by node, for the
     * nodes of the window [wx0, wx1) x [wy0, wy1) (the whole grid for a bucket).
     */
    private void decideWindow(int gw, int gh, int wx0, int wy0, int wx1, int wy1) {
        SamplerSettings s = settings;
        policy.beginBucket(policy.needsFullDepth() ? fullDepth : null);
        if (context && s.maxStep > s.minStep) {
            // The coarse grid first: every top-level node's corners, which the nodes take anyway.
            for (int y = 0; y < gh; y += s.maxStep) {
                for (int x = 0; x < gw; x += s.maxStep) {
                    take(x + y * gw);
                }
            }
        }
        for (int x = wx0; x < wx1; x += s.maxStep) {
            for (int y = wy0; y < wy1; y += s.maxStep) {
                refine(x, y, s.maxStep, s.topThreshold);
            }
        }
    }

    /**
     * Traces a learning patch: its grid's coarse points everywhere (the margin's context) and
     * every point of its node window (full depth); returns the grid. Counts the samples, shows
     * nothing.
     */
    SampleGrid tracePatch(LearnPatches.Patch patch) {
        BucketGeometry g = patch.geometry();
        SamplerSettings s = settings;
        SampleGrid traced = layout(g.gridWidth(), g.gridHeight(), patch.originX(), patch.originY());
        for (int y = 0; y < traced.height; y++) {
            for (int x = 0; x < traced.width; x++) {
                boolean coarse = x % s.maxStep == 0 && y % s.maxStep == 0;
                boolean inWindow = x >= g.windowX0() && x <= g.windowX1() && y >= g.windowY0() && y <= g.windowY1();
                if (coarse || inWindow) {
                    int i = traced.index(x, y);
                    trace(traced, i);
                    countTaken(traced, i);
                }
            }
        }
        return traced;
    }

    /** Takes grid point i from the bucket's traced patches, uncounted; false when no patch holds it. */
    private boolean takeKnown(int i) {
        int x = i % grid.width;
        int y = i / grid.width;
        for (PatchSamples.Known k : known) {
            int lx = x - k.offsetX();
            int ly = y - k.offsetY();
            if (lx >= 0 && ly >= 0 && lx < k.grid().width && ly < k.grid().height) {
                int from = k.grid().index(lx, ly);
                if (k.grid().isSampled(from)) {
                    copyTraced(k.grid(), from, i);
                    return true;
                }
            }
        }
        return false;
    }

    /** Every traced patch point the policy left unsampled goes into the grid: patch pixels end at full depth. */
    private void takeAllKnown() {
        for (PatchSamples.Known k : known) {
            SampleGrid from = k.grid();
            for (int ly = 0; ly < from.height; ly++) {
                for (int lx = 0; lx < from.width; lx++) {
                    int f = from.index(lx, ly);
                    int to = grid.index(lx + k.offsetX(), ly + k.offsetY());
                    if (from.isSampled(f) && !grid.isSampled(to)) {
                        copyTraced(from, f, to);
                    }
                }
            }
        }
    }

    /** Copies a traced sample into grid point {@code to}, as tracing it there would have set it. */
    private void copyTraced(SampleGrid from, int f, int to) {
        float filledAlpha = grid.alpha[to];
        boolean wasFilled = grid.state[to] == SampleGrid.FILLED;
        grid.copySample(from, f, to);
        if (wasFilled && settings.samplesPerPoint > 1) {
            grid.alpha[to] = retracedAlpha(filledAlpha, from.alpha[f]);
        }
    }

    /**
     * Decides a recorded full-depth bucket again with this refiner's policy, tracing nothing, and
     * returns the summed squared difference of its filtered pixels from the full-depth ones, in
     * display colour (what an image's PSNR measures), all three channels. The samples the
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
        grid = layout(gw, gh, full.originX, full.originY);
        fullDepth = full;
        decideWindow(gw, gh, bucket.windowX0(), bucket.windowY0(), bucket.windowX1(), bucket.windowY1());
        long inWindow = 0;
        for (int y = bucket.windowY0(); y <= bucket.windowY1(); y++) {
            for (int x = bucket.windowX0(), i = grid.index(x, y); x <= bucket.windowX1(); x++, i++) {
                inWindow += grid.isSampled(i) ? 1 : 0;
            }
        }
        replaySamples = inWindow;
        float[] mine = filterPixels(grid, bucket.x0(), bucket.y0(), bucket.width(), bucket.height(), bucket.border());
        float[] best;
        synchronized (fullPixels) {
            if (fullPixels[0] == null) {
                float[] p = filterPixels(full, bucket.x0(), bucket.y0(), bucket.width(), bucket.height(), bucket.border());
                for (int i = 0; i < p.length; i++) {
                    p[i] = DisplayColour.encodeFast(p[i]);
                }
                fullPixels[0] = p;
            }
            best = fullPixels[0];
        }
        double sum = 0;
        for (int i = 0; i < mine.length; i += 4) {
            double e = 0;
            for (int c = 0; c < 3; c++) {
                double d = DisplayColour.encodeFast(mine[i + c]) - best[i + c];
                e += d * d;
            }
            if (Double.isFinite(e)) {
                sum += e;
            }
        }
        grid = null;
        fullDepth = null;
        return sum;
    }

    private SampleGrid layout(int gw, int gh, int sx0, int sy0) {
        SamplerSettings s = settings;
        SampleGrid g = new SampleGrid(gw, gh, sx0, sy0);
        float invSubpixel = 1.0f / s.subpixelsPerPixel;
        for (int y = 0, index = 0; y < gh; y++) {
            for (int x = 0; x < gw; x++, index++) {
                int sx = sx0 + x;
                int sy = sy0 + y;
                int j = sx & (s.sigmaLength - 1);
                int k = sy & (s.sigmaLength - 1);
                int qmc = (j << s.sigmaOrder) + QMC.sigma(k, s.sigmaOrder);
                float dx = s.useJitter ? (float) QMC.halton(0, k) : 0.5f;
                float dy = s.useJitter ? (float) QMC.halton(0, j) : 0.5f;
                float rx = (sx + dx) * invSubpixel;
                float ry = (sy + dy) * invSubpixel;
                ry = s.imageHeight - ry;
                g.rasterX[index] = rx;
                g.rasterY[index] = ry;
                g.qmcIndex[index] = qmc;
                g.normalX[index] = 1f;
                g.normalY[index] = 1f;
                g.normalZ[index] = 1f;
            }
        }
        return g;
    }

    private void refine(int x, int y, int step, float threshold) {
        SampleGrid g = grid;
        int i00 = x + y * g.width;
        int i01 = i00 + step * g.width;
        int i10 = i00 + step;
        int i11 = i10 + step * g.width;
        take(i00);
        take(i01);
        take(i10);
        take(i11);
        if (step > settings.minStep) {
            int level = settings.levelOf(step);
            int slot = level - topLevel;
            node.set(g, x, y, step, level, threshold);
            counters.nodesVisited[slot]++;
            boolean split;
            // Time one decision in TIMING_STRIDE and scale: an unbiased estimate of the policy's
            // share that does not itself cost two clock reads per node.
            if ((decisions++ & (TIMING_STRIDE - 1)) == 0) {
                long t0 = System.nanoTime();
                split = policy.refine(node);
                counters.policyNanos += (System.nanoTime() - t0) * TIMING_STRIDE;
            } else {
                split = policy.refine(node);
            }
            if (split) {
                counters.nodesRefined[slot]++;
                int half = step >> 1;
                float next = threshold * 2;
                if (context) {
                    // The five new points before any child is decided: the children's context.
                    take(i00 + half);
                    take(i00 + half * g.width);
                    take(i00 + half + half * g.width);
                    take(i10 + half * g.width);
                    take(i01 + half);
                }
                refine(x, y, half, next);
                refine(x + half, y, half, next);
                refine(x, y + half, half, next);
                refine(x + half, y + half, half, next);
                return;
            }
        }
        float ds = 1.0f / step;
        for (int i = 0; i <= step; i++) {
            for (int j = 0; j <= step; j++) {
                int p = x + i + (y + j) * g.width;
                if (g.state[p] == SampleGrid.EMPTY) {
                    g.bilerp(p, i00, i01, i10, i11, i * ds, j * ds);
                }
            }
        }
    }

    private void take(int i) {
        if (grid.state[i] == SampleGrid.SAMPLED) {
            return;
        }
        if (known != null && takeKnown(i)) {
            return;
        }
        if (fullDepth != null) {
            copyTraced(fullDepth, i, i);
        } else {
            trace(grid, i);
        }
        countTaken(grid, i);
    }

    /** Counts point i of {@code g} as a sample taken (and a non-finite one, when its colour is). */
    private void countTaken(SampleGrid g, int i) {
        counters.samplesTaken++;
        if (!Float.isFinite(g.red[i]) || !Float.isFinite(g.green[i]) || !Float.isFinite(g.blue[i])) {
            counters.nonFiniteSamples++;
        }
    }

    /**
     * The alpha Sunflow gives a filled point traced with several rays per point, from its filled
     * alpha and the alpha of the same point traced fresh (hits / n): the hits added one by one to
     * the filled value, then scaled, in Sunflow's float order.
     */
    private float retracedAlpha(float filledAlpha, float freshAlpha) {
        int n = settings.samplesPerPoint;
        int hits = Math.round(freshAlpha * n);
        float a = filledAlpha;
        for (int k = 0; k < hits; k++) {
            a += 1f;
        }
        return a * (float) (1.0 / n);
    }

    /** Traces grid point i as Sunflow's bucket sampler would. */
    private void trace(SampleGrid g, int i) {
        float x = g.rasterX[i];
        float y = g.rasterY[i];
        int qmc = g.qmcIndex[i];
        double q0 = QMC.halton(1, qmc);
        double q1 = QMC.halton(2, qmc);
        double q2 = QMC.halton(3, qmc);
        int n = settings.samplesPerPoint;
        if (n > 1) {
            // Several rays per point: colours and coverage add up; no instance, shader or normal is kept.
            float r = 0f;
            float gr = 0f;
            float b = 0f;
            // Sunflow resets the colour of a filled point it traces, but not its coverage: the rays'
            // hits add to the interpolated alpha (BucketRenderer.ImageSample.add). Mirror that.
            float a = g.state[i] == SampleGrid.FILLED ? g.alpha[i] : 0f;
            double inv = 1.0 / n;
            for (int k = 0; k < n; k++) {
                ShadingState state;
                if (k == 0) {
                    state = scene.getRadiance(istate, x, y, q1, q2, q0, qmc, 4, null);
                } else {
                    double time = QMC.mod1(q0 + k * inv);
                    double lensU = QMC.mod1(q1 + QMC.halton(0, k));
                    double lensV = QMC.mod1(q2 + QMC.halton(1, k));
                    state = scene.getRadiance(istate, x, y, lensU, lensV, time, qmc + k, 4, null);
                }
                if (state != null) {
                    float[] c = state.getResult().getRGB();
                    r += c[0];
                    gr += c[1];
                    b += c[2];
                    a += state.getInstance() == null ? 0 : 1;
                }
            }
            float scale = (float) inv;
            g.red[i] = r * scale;
            g.green[i] = gr * scale;
            g.blue[i] = b * scale;
            g.alpha[i] = a * scale;
        } else {
            ShadingState state = scene.getRadiance(istate, x, y, q1, q2, q0, qmc, 4, null);
            if (state == null) {
                g.red[i] = 0f;
                g.green[i] = 0f;
                g.blue[i] = 0f;
            } else {
                Color c = state.getResult();
                float[] rgb = c.getRGB();
                g.red[i] = rgb[0];
                g.green[i] = rgb[1];
                g.blue[i] = rgb[2];
                g.shader[i] = state.getShader();
                g.instance[i] = state.getInstance();
                Vector3 normal = state.getNormal();
                if (normal != null) {
                    g.normalX[i] = normal.x;
                    g.normalY[i] = normal.y;
                    g.normalZ[i] = normal.z;
                }
                g.alpha[i] = state.getInstance() == null ? 0 : 1;
            }
        }
        g.encodeDisplay(i);
        g.state[i] = SampleGrid.SAMPLED;
    }

    private void countSamplesPerPixel(int x0, int y0, int bw, int bh, int border) {
        if (samplesPerPixel == null) {
            return;
        }
        int sps = settings.subpixelsPerPixel;
        for (int y = 0; y < bh; y++) {
            for (int x = 0; x < bw; x++) {
                int count = 0;
                for (int j = 0; j < sps; j++) {
                    for (int i = 0; i < sps; i++) {
                        if (grid.isSampled(grid.index(x * sps + border + i, y * sps + border + j))) {
                            count++;
                        }
                    }
                }
                samplesPerPixel[(x0 + x) + (y0 + y) * settings.imageWidth] = count * settings.samplesPerPoint;
            }
        }
    }

    private void filter(Display display, int x0, int y0, int bw, int bh) {
        float[] rgba = filterPixels(grid, x0, y0, bw, bh, settings.filterBorder);
        Color[] rgb = new Color[bw * bh];
        float[] alpha = new float[bw * bh];
        for (int i = 0; i < rgb.length; i++) {
            rgb[i] = new Color(rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]);
            alpha[i] = rgba[4 * i + 3];
        }
        display.imageUpdate(x0, y0, bw, bh, rgb, alpha);
    }

    /**
     * The pixels (x0, y0, bw, bh) filtered from grid {@code g}, whose first pixel's first subpixel
     * is grid point (border, border): red, green, blue, alpha per pixel, row by row.
     */
    private float[] filterPixels(SampleGrid g, int x0, int y0, int bw, int bh, int border) {
        SamplerSettings s = settings;
        float[] rgba = new float[4 * bw * bh];
        int fs = s.filterBorder;
        int shift = border - fs;
        float fhs = s.filterHalfSize;
        int sps = s.subpixelsPerPixel;
        float cy = s.imageHeight - (y0 + 0.5f);
        for (int y = 0, index = 0; y < bh; y++, cy--) {
            float cx = x0 + 0.5f;
            for (int x = 0; x < bw; x++, index++, cx++) {
                float r = 0f;
                float gr = 0f;
                float b = 0f;
                float a = 0f;
                float weight = 0f;
                for (int j = -fs, sy = y * sps + shift; j <= fs; j++, sy++) {
                    for (int i = -fs, sx = x * sps + shift, p = sx + sy * g.width; i <= fs; i++, sx++, p++) {
                        float dx = g.rasterX[p] - cx;
                        if (Math.abs(dx) > fhs) {
                            continue;
                        }
                        float dy = g.rasterY[p] - cy;
                        if (Math.abs(dy) > fhs) {
                            continue;
                        }
                        float f = s.filter.get(dx, dy);
                        if (g.hasColour(p)) {
                            r += f * g.red[p];
                            gr += f * g.green[p];
                            b += f * g.blue[p];
                        }
                        a += f * g.alpha[p];
                        weight += f;
                    }
                }
                float invWeight = 1.0f / weight;
                rgba[4 * index] = r * invWeight;
                rgba[4 * index + 1] = gr * invWeight;
                rgba[4 * index + 2] = b * invWeight;
                rgba[4 * index + 3] = a * invWeight;
            }
        }
        return rgba;
    }
}
