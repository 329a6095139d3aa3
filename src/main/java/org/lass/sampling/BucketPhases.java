package org.lass.sampling;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.lass.grid.SampleGrid;
import org.sunflow.core.Display;
import org.sunflow.core.Scene;
import org.sunflow.system.UI;
import org.sunflow.system.UI.Module;

/**
 * One render's buckets on the render threads, phase by phase: a phase is a set of buckets (indices
 * into the bucket order) rendered with one policy, or a set of learning patches traced at full
 * depth. It holds what every phase of the render shares (the display, the samples per pixel, the
 * total counters, Sunflow's progress) and waits for a phase's threads, interrupted or not, before
 * it returns.
 *
 * <p>With {@link GridReplay} it is the sampler's public replay API: a render's plan ({@code
 * org.lass.learning}) traces patches and renders buckets through it, never through the refiner.
 */
public final class BucketPhases {
    private final SamplerSettings settings;
    private final Scene scene;
    private final RenderSession session;
    private final int[] bucketCoords;
    private final Display display;
    private final int[] samplesPerPixel;
    private final RenderCounters total;
    private final int threadCount;
    private final Progress progress = new Progress();

    /** What one phase did, and the first failure of its threads (or null). */
    public record PhaseResult(PhaseStats stats, Throwable failure) {
    }

    BucketPhases(SamplerSettings settings, Scene scene, RenderSession session, int[] bucketCoords, Display display,
                 int[] samplesPerPixel, RenderCounters total, int threadCount) {
        this.settings = settings;
        this.scene = scene;
        this.session = session;
        this.bucketCoords = bucketCoords;
        this.display = display;
        this.samplesPerPixel = samplesPerPixel;
        this.total = total;
        this.threadCount = threadCount;
    }

    public SamplerSettings settings() {
        return settings;
    }

    public RenderSession session() {
        return session;
    }

    /** Buckets in this render's bucket order. */
    public int buckets() {
        return bucketCoords.length / 2;
    }

    /** The indices 0 .. buckets() - 1: every bucket in bucket order. */
    public int[] allBuckets() {
        int buckets = buckets();
        int[] all = new int[buckets];
        for (int b = 0; b < buckets; b++) {
            all[b] = b;
        }
        return all;
    }

    /** Whether the render was cancelled or this thread interrupted. */
    public boolean stopped() {
        return session.isCancelled() || UI.taskCanceled() || Thread.currentThread().isInterrupted();
    }

    private long bucketPixels(int b) {
        SamplerSettings s = settings;
        int x0 = bucketCoords[2 * b] * s.bucketSize;
        int y0 = bucketCoords[2 * b + 1] * s.bucketSize;
        return (long) Math.min(s.bucketSize, s.imageWidth - x0) * Math.min(s.bucketSize, s.imageHeight - y0);
    }

    /**
     * Traces patches [from, to) at full depth on the render threads; each goes to the observer
     * (sequence = its index) and into {@code traced}, and its grid into {@code grids} (when not null).
     */
    public PhaseResult tracePatches(List<Patch> patches, int from, int to, BucketObserver observer,
                             PatchSamples traced, List<SampleGrid> grids) {
        SamplerSettings s = settings;
        long start = System.nanoTime();
        RenderCounters phase = new RenderCounters(s.levelOf(s.maxStep), s.decisionLevels());
        AtomicInteger next = new AtomicInteger(from);
        SampleGrid[] byIndex = new SampleGrid[to - from];
        List<BucketRefiner> refiners = new ArrayList<>();
        List<Thread> threads = new ArrayList<>();
        Throwable[] failure = new Throwable[1];
        for (int t = 0; t < threadCount; t++) {
            BucketRefiner refiner = new BucketRefiner(s, scene, new FullPolicy(), null, null);
            refiners.add(refiner);
            Thread w = new Thread(() -> {
                try {
                    for (int p; !Thread.currentThread().isInterrupted() && failure[0] == null && !session.isCancelled()
                        && (p = next.getAndIncrement()) < to; ) {
                        Patch patch = patches.get(p);
                        SampleGrid grid = refiner.tracePatch(patch);
                        traced.add(patch, grid);
                        byIndex[p - from] = grid;
                        observer.bucketDone(p, patch.geometry(), grid);
                    }
                } catch (Throwable e) {
                    synchronized (failure) {
                        if (failure[0] == null) {
                            failure[0] = e;
                        }
                    }
                }
            }, "lass-patch-" + t);
            w.setPriority(scene.getThreadPriority());
            threads.add(w);
            w.start();
        }
        joinAll(threads, () -> { });
        long pixels = 0;
        for (int p = from; p < to; p++) {
            pixels += patches.get(p).pixels();
        }
        if (grids != null) {
            grids.addAll(Arrays.asList(byIndex));
        }
        for (BucketRefiner r : refiners) {
            scene.accumulateStats(r.intersectionState());
            phase.add(r.counters());
        }
        total.add(phase);
        return new PhaseResult(new PhaseStats(to - from, pixels, phase, System.nanoTime() - start), failure[0]);
    }

    /**
     * Renders the given buckets (indices into the bucket order) on the render threads with the
     * session's observers; returns when all are done.
     */
    public PhaseResult runPhase(int[] buckets, PolicyFactory policies, PatchSamples traced) {
        SamplerSettings s = settings;
        long start = System.nanoTime();
        RenderCounters phase = new RenderCounters(s.levelOf(s.maxStep), s.decisionLevels());
        List<BucketObserver> observers = session.observers();
        List<Worker> workers = new ArrayList<>();
        Dispatcher dispatcher = new Dispatcher(buckets, progress);
        for (int t = 0; t < threadCount; t++) {
            RefinePolicy policy = policies.create(s);
            Worker w = new Worker(t, new BucketRefiner(s, scene, policy, samplesPerPixel, session.replay())
                .reusing(traced).probing(session.probes()), display, dispatcher, observers);
            w.setPriority(scene.getThreadPriority());
            workers.add(w);
            w.start();
        }
        joinAll(workers, dispatcher::stop);
        Throwable failure = null;
        for (Worker w : workers) {
            scene.accumulateStats(w.refiner.intersectionState());
            phase.add(w.refiner.counters());
            if (failure == null && w.failure != null) {
                failure = w.failure;
            }
        }
        total.add(phase);
        long pixels = 0;
        for (int b : buckets) {
            pixels += bucketPixels(b);
        }
        return new PhaseResult(new PhaseStats(buckets.length, pixels, phase, System.nanoTime() - start), failure);
    }

    /**
     * Waits until every worker has ended. An interrupt of the render thread (Ctrl-C, a window's
     * Cancel) stops the workers after their current bucket, and is still waited for: their
     * counters are read and the image ended only when no worker writes any more. The interrupt
     * is kept for the caller.
     */
    private static void joinAll(List<? extends Thread> workers, Runnable stop) {
        boolean interrupted = false;
        for (Thread w : workers) {
            while (w.isAlive()) {
                try {
                    w.join();
                } catch (InterruptedException e) {
                    if (!interrupted) {
                        interrupted = true;
                        stop.run();
                        for (Thread other : workers) {
                            other.interrupt();
                        }
                        UI.printError(Module.BCKT, "Bucket processing was interrupted");
                    }
                }
            }
        }
        if (interrupted) {
            Thread.currentThread().interrupt();
        }
    }

    /** Buckets done over all phases, for Sunflow's progress display. */
    private static final class Progress {
        private int done;

        synchronized void advance() {
            UI.taskUpdate(done++);
        }
    }

    /** Hands out a phase's bucket indices in order; stops when cancelled or when a worker failed. */
    private final class Dispatcher {
        private final int[] buckets;
        private final Progress progress;
        private int next;
        private volatile boolean stop;

        Dispatcher(int[] buckets, Progress progress) {
            this.buckets = buckets;
            this.progress = progress;
        }

        synchronized int nextBucket() {
            if (stop || next >= buckets.length || session.isCancelled() || UI.taskCanceled()) {
                return -1;
            }
            progress.advance();
            return buckets[next++];
        }

        void stop() {
            stop = true;
        }
    }

    private final class Worker extends Thread {
        private final int threadId;
        private final BucketRefiner refiner;
        private final Display display;
        private final Dispatcher dispatcher;
        private final List<BucketObserver> observers;
        private volatile Throwable failure;

        Worker(int threadId, BucketRefiner refiner, Display display, Dispatcher dispatcher,
               List<BucketObserver> observers) {
            super("lass-bucket-" + threadId);
            this.threadId = threadId;
            this.refiner = refiner;
            this.display = display;
            this.dispatcher = dispatcher;
            this.observers = observers;
        }

        @Override
        public void run() {
            try {
                for (int b; !isInterrupted() && (b = dispatcher.nextBucket()) >= 0; ) {
                    refiner.renderBucket(display, bucketCoords[2 * b], bucketCoords[2 * b + 1], b, threadId,
                        observers);
                }
            } catch (Throwable t) {
                failure = t;
                dispatcher.stop();
            }
        }
    }
}
