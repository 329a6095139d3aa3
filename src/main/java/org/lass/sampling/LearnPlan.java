package org.lass.sampling;

/**
 * A render that learns inside itself: a share of the buckets ({@link LearnBuckets}) first, with the
 * session's policy (full depth) and {@code observer} (the training instances, in bucket order), then
 * {@code learner} on the calling thread, then the other buckets with the policy it returns. One
 * Sunflow render call, one image.
 *
 * @param share the share of buckets rendered first, in (0, 1)
 * @param observer sees the first phase's buckets only, with sequence numbers 0, 1, ... in bucket order
 * @param learner makes the second phase's policy
 */
public record LearnPlan(double share, BucketObserver observer, Learner learner) {
    public LearnPlan {
        if (!(share > 0 && share < 1)) {
            throw new IllegalArgumentException("the learning share must be in (0, 1), got " + share);
        }
        if (observer == null || learner == null) {
            throw new IllegalArgumentException("a learning plan needs an observer and a learner");
        }
    }
}
