package org.lass.sampling;

/**
 * How a session's buckets render when they do not render in one phase with the session's policy:
 * a render that learns inside itself ({@code learning.LearnPlan}: full-depth patches, the learning,
 * the rest adaptively, or in waves). Declared here and implemented above, so the sampler starts a
 * learning without knowing it; the plan works through the public {@link BucketPhases} and
 * {@link GridReplay} and reports its phases with {@link RenderSession#learned}.
 */
public interface RenderPlan {
    /** What the sampler's settings table says of the plan (the text after "Learning:"). */
    String describe();

    /**
     * Renders every bucket of {@code phases} in the plan's phases, on the render threads; returns the
     * first failure, or null. Called once, on the render's own thread.
     */
    Throwable render(BucketPhases phases);
}
