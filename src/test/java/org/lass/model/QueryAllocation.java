package org.lass.model;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.management.ManagementFactory;

/** What a back end allocates on its hot path: the bytes a million queries take, after a warm-up. */
final class QueryAllocation {
    private QueryAllocation() {
    }

    /**
     * Bytes this thread allocates over 1,000,000 queries of {@code backend} (after 200,000 to warm
     * the JIT), cycling through {@code inputs} (a power-of-two count). Fails if the answers sum to 0.
     */
    static long overAMillionQueries(RefineClassifier backend, double[][] inputs) {
        int mask = inputs.length - 1;
        assertTrue(inputs.length > 0 && (inputs.length & mask) == 0, "inputs must be a power of two");
        com.sun.management.ThreadMXBean threads = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        long id = Thread.currentThread().getId();
        double sum = 0;
        for (int i = 0; i < 200_000; i++) {
            sum += backend.probabilityOfRefine(inputs[i & mask]);
        }
        long before = threads.getThreadAllocatedBytes(id);
        for (int i = 0; i < 1_000_000; i++) {
            sum += backend.probabilityOfRefine(inputs[i & mask]);
        }
        long allocated = threads.getThreadAllocatedBytes(id) - before;
        assertTrue(sum > 0);
        return allocated;
    }
}
