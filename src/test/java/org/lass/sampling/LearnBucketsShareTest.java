package org.lass.sampling;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The default learning share: one bucket in ten, but 16 buckets at least (share 0.25 at most) and 48 at most. */
class LearnBucketsShareTest {
    @Test
    void tenPercentBetweenTheBounds() {
        // gumbo_teapot at 800x450: 25 x 15 buckets.
        assertEquals(LearnBuckets.DEFAULT_SHARE, LearnBuckets.defaultShare(25, 15));
        assertEquals(38, LearnBuckets.count(25, 15, LearnBuckets.defaultShare(25, 15)), 1);
    }

    @Test
    void aSmallImageGetsSixteenBucketsAndALargeOneFortyEight() {
        // 400x225: 13 x 8 = 104 buckets; 10% would be 10.
        int small = LearnBuckets.count(13, 8, LearnBuckets.defaultShare(13, 8));
        assertTrue(small >= 15 && small <= 17, "16 wanted, got " + small);
        // 1280x720: 40 x 23 = 920 buckets; 10% would be 92.
        int large = LearnBuckets.count(40, 23, LearnBuckets.defaultShare(40, 23));
        assertTrue(large >= 47 && large <= 49, "48 wanted, got " + large);
        // 160x96: 5 x 3 buckets; 16 would be all of them: a quarter.
        assertEquals(LearnBuckets.DEFAULT_MAX_SHARE, LearnBuckets.defaultShare(5, 3));
    }
}
