package org.lass.sampling;

/**
 * What one phase of a learning render ({@link RenderPlan}) cost.
 *
 * @param buckets buckets rendered in the phase
 * @param pixels image pixels those buckets cover
 * @param counters the phase's counters, summed over threads
 * @param nanos wall time of the phase
 */
public record PhaseStats(int buckets, long pixels, RenderCounters counters, long nanos) {
    /** Primary samples (eye rays) per pixel of the phase's buckets, filter border included. */
    public double samplesPerPixel(SamplerSettings settings) {
        return pixels == 0 ? 0 : (double) counters.samplesTaken * settings.samplesPerPoint / pixels;
    }

    /** This phase and {@code other} as one (their buckets, pixels, counters and times added). */
    public PhaseStats plus(PhaseStats other) {
        RenderCounters both = new RenderCounters(counters.topLevel, counters.levels());
        both.add(counters);
        both.add(other.counters);
        return new PhaseStats(buckets + other.buckets, pixels + other.pixels, both, nanos + other.nanos);
    }

    public double seconds() {
        return nanos / 1e9;
    }
}
