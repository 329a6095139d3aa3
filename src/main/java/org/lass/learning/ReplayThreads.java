package org.lass.learning;

import java.util.ArrayList;
import java.util.List;
import java.util.function.IntConsumer;

/** The threads a quality match replays its kept buckets on. */
final class ReplayThreads {
    private ReplayThreads() {
    }

    /**
     * Runs {@code job} for 0 .. n-1 on up to {@code threads} threads (this one included), job b on
     * worker b mod workers; the first failure is thrown.
     */
    static void run(int threads, int n, IntConsumer job) {
        int workers = Math.max(1, Math.min(threads, n));
        List<Thread> started = new ArrayList<>();
        Throwable[] failure = new Throwable[1];
        for (int w = 0; w < workers; w++) {
            int first = w;
            Runnable run = () -> {
                try {
                    for (int b = first; b < n; b += workers) {
                        job.accept(b);
                    }
                } catch (RuntimeException | Error e) {
                    synchronized (failure) {
                        failure[0] = e;
                    }
                }
            };
            if (w == workers - 1) {
                run.run();
            } else {
                Thread t = new Thread(run, "lass-quality-" + w);
                t.start();
                started.add(t);
            }
        }
        for (Thread t : started) {
            try {
                t.join();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("interrupted while matching the quality", e);
            }
        }
        if (failure[0] instanceof RuntimeException e) {
            throw e;
        } else if (failure[0] instanceof Error e) {
            throw e;
        }
    }
}
