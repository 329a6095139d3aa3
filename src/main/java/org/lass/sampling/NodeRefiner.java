package org.lass.sampling;

import java.util.List;
import org.lass.grid.Node;
import org.lass.grid.SampleGrid;

/**
 * The recursive refinement of one grid, as Sunflow's bucket sampler refines: node by node (x
 * outer, y inner; children 00, 10, 01, 11), it takes the node's four corners, asks the policy
 * whether to split, recurses into the children of a split node and fills an unsplit one
 * bilinearly (first fill wins). A corner is taken from the bucket's traced learning patches, else
 * from the full-depth grid, else traced. Counts what it visits and takes. One per render thread.
 */
final class NodeRefiner {
    /** One decision in this many is timed. */
    private static final int TIMING_STRIDE = 16;
    private final SamplerSettings settings;
    private final RefinePolicy policy;
    private final GridTracer tracer;
    private final RenderCounters counters;
    private final Node node = new Node();
    private final int topLevel;
    private final boolean context;
    private long decisions;
    private SampleGrid grid;
    private SampleGrid fullDepth;
    /** The current grid's traced patches, or null. */
    private List<PatchSamples.Known> known;

    NodeRefiner(SamplerSettings settings, RefinePolicy policy, GridTracer tracer, RenderCounters counters) {
        this.settings = settings;
        this.policy = policy;
        this.tracer = tracer;
        this.counters = counters;
        this.topLevel = settings.levelOf(settings.maxStep);
        this.context = policy.wantsContext();
        node.topStep(settings.maxStep);
    }

    /**
     * Takes the grid's samples and fills the rest as the policy decides, for the nodes of the
     * window [wx0, wx1) x [wy0, wy1) (the whole grid for a bucket). {@code fullDepth} (or null) is
     * copied from instead of tracing; the points of {@code patches} (or null) are copied first,
     * and every patch point the policy left unsampled is copied at the end (patch pixels end at
     * full depth).
     */
    void decide(SampleGrid g, SampleGrid full, List<PatchSamples.Known> patches, int wx0, int wy0, int wx1, int wy1) {
        grid = g;
        fullDepth = full;
        known = patches;
        try {
            SamplerSettings s = settings;
            policy.beginBucket(policy.needsFullDepth() ? fullDepth : null);
            if (context && s.maxStep > s.minStep) {
                // The coarse grid first: every top-level node's corners, which the nodes take anyway.
                for (int y = 0; y < g.height; y += s.maxStep) {
                    for (int x = 0; x < g.width; x += s.maxStep) {
                        take(x + y * g.width);
                    }
                }
            }
            for (int x = wx0; x < wx1; x += s.maxStep) {
                for (int y = wy0; y < wy1; y += s.maxStep) {
                    refine(x, y, s.maxStep, s.topThreshold);
                }
            }
            if (known != null) {
                takeAllKnown();
            }
        } finally {
            grid = null;
            fullDepth = null;
            known = null;
        }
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
            tracer.copyTraced(grid, fullDepth, i, i);
        } else {
            tracer.trace(grid, i);
        }
        counters.sampleTaken(grid, i);
    }

    /** Takes grid point i from the traced patches, uncounted; false when no patch holds it. */
    private boolean takeKnown(int i) {
        int x = i % grid.width;
        int y = i / grid.width;
        for (PatchSamples.Known k : known) {
            int lx = x - k.offsetX();
            int ly = y - k.offsetY();
            if (lx >= 0 && ly >= 0 && lx < k.grid().width && ly < k.grid().height) {
                int from = k.grid().index(lx, ly);
                if (k.grid().isSampled(from)) {
                    tracer.copyTraced(grid, k.grid(), from, i);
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
                        grid.copySample(from, f, to);
                    }
                }
            }
        }
    }
}
