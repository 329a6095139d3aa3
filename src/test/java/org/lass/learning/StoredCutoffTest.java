package org.lass.learning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/**
 * The rule that keeps a stored cutoff on a store hit's probe ({@link StoredCutoff#decide}): kept
 * unless its error's lower bound over the rule's passes the promise, its samples plainly exceed the
 * rule's, or the rule dominates it on the probe. The render-level behaviour is
 * {@code render.StoreHitTest}'s.
 */
class StoredCutoffTest {
    @Test
    void thePromiseIsHalfADecibelOfSquaredError() {
        assertEquals(Math.pow(10, 0.05), StoredCutoff.PROMISE_ERROR_RATIO, 1e-12);
        assertEquals(0.5, StoredCutoff.PROMISE_DB);
    }

    @Test
    void keptWithinThePromiseAndCheaper() {
        assertTrue(StoredCutoff.decide(0.9, 0.8, true), "cheaper, its error's bound under the rule's");
        assertTrue(StoredCutoff.decide(1.12, 0.8, true), "just inside the promise (1.122x)");
        assertTrue(StoredCutoff.decide(0.0, 1.1, false), "a little dearer but more accurate");
    }

    @Test
    void refusedPastThePromisePlainlyDearerOrDominated() {
        assertFalse(StoredCutoff.decide(1.13, 0.5, true), "its error surely past the promise");
        assertFalse(StoredCutoff.decide(Double.POSITIVE_INFINITY, 0.5, true), "errors where the rule has none");
        assertFalse(StoredCutoff.decide(0.5, EarlyCheck.EARLY_LOSS, false), "plainly dearer");
        assertFalse(StoredCutoff.decide(0.5, 1.0, true), "as dear as the rule and no better");
    }
}
