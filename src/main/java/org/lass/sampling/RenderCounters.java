package org.lass.sampling;

import org.lass.grid.SampleGrid;

/**
 * What a render cost, per thread and then merged: nodes visited and refined per level, grid
 * samples traced, time spent deciding. Level index 0 is the coarsest level of the render.
 */
public final class RenderCounters {
    public final int topLevel;
    public final long[] nodesVisited;
    public final long[] nodesRefined;
    /** Grid samples taken (traced, or copied from the full-depth pass for the oracle). */
    public long samplesTaken;
    /** Samples traced only to give a policy the full depth (oracle); not part of its cost. */
    public long fullDepthSamples;
    /** Samples whose radiance was NaN or infinite. */
    public long nonFiniteSamples;
    /** Time in the policy, estimated from one decision in sixteen (scaled), summed over threads. */
    public long policyNanos;
    public long buckets;

    public RenderCounters(int topLevel, int levels) {
        this.topLevel = topLevel;
        nodesVisited = new long[levels];
        nodesRefined = new long[levels];
    }

    /** Counts point i of {@code g} as a sample taken (and a non-finite one, when its colour is). */
    void sampleTaken(SampleGrid g, int i) {
        samplesTaken++;
        if (!Float.isFinite(g.red[i]) || !Float.isFinite(g.green[i]) || !Float.isFinite(g.blue[i])) {
            nonFiniteSamples++;
        }
    }

    public int levels() {
        return nodesVisited.length;
    }

    public synchronized void add(RenderCounters other) {
        for (int i = 0; i < nodesVisited.length; i++) {
            nodesVisited[i] += other.nodesVisited[i];
            nodesRefined[i] += other.nodesRefined[i];
        }
        samplesTaken += other.samplesTaken;
        fullDepthSamples += other.fullDepthSamples;
        nonFiniteSamples += other.nonFiniteSamples;
        policyNanos += other.policyNanos;
        buckets += other.buckets;
    }

    public long totalVisited() {
        long s = 0;
        for (long v : nodesVisited) {
            s += v;
        }
        return s;
    }

    public long totalRefined() {
        long s = 0;
        for (long v : nodesRefined) {
            s += v;
        }
        return s;
    }
}
