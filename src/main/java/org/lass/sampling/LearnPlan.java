package org.lass.sampling;

/**
 * A render that learns inside itself: {@code patches} small patches spread over the image
 * ({@link LearnPatches}) first at full depth, each handed to {@code observer} (the training
 * instances and the quality match, in patch order), then {@code learner} on the calling thread,
 * then every bucket with the policy it returns, taking the patches' samples instead of tracing
 * them again. One Sunflow render call, one image.
 *
 * @param patches how many patches to trace (fewer when the image has fewer cells that hold one)
 * @param observer sees the patches only, with sequence numbers 0, 1, ... in patch order
 * @param learner makes the buckets' policy
 */
public record LearnPlan(int patches, BucketObserver observer, Learner learner) {
    public LearnPlan {
        if (patches < 1) {
            throw new IllegalArgumentException("a learning plan needs at least one patch, got " + patches);
        }
        if (observer == null || learner == null) {
            throw new IllegalArgumentException("a learning plan needs an observer and a learner");
        }
    }
}
