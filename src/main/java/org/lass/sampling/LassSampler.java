package org.lass.sampling;

import java.util.ArrayList;
import java.util.List;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.sunflow.PluginRegistry;
import org.sunflow.core.BucketOrder;
import org.sunflow.core.Display;
import org.sunflow.core.ImageSampler;
import org.sunflow.core.Options;
import org.sunflow.core.Scene;
import org.sunflow.core.bucket.BucketOrderFactory;
import org.sunflow.system.UI;
import org.sunflow.system.UI.Module;

/**
 * lass's image sampler, registered in Sunflow's plugin table as {@value #NAME}: buckets in
 * Sunflow's orders, one thread per {@code scene.getThreads()}, the shared-corner subpixel grid of
 * the stock bucket sampler, and a pluggable {@link RefinePolicy}.
 *
 * <p>Settings are Sunflow's ({@code aa.min}, {@code aa.max}, {@code aa.contrast}, {@code filter},
 * {@code bucket.size}, ...) plus {@value RenderSession#OPTION} (a session registered by the caller),
 * or, from a scene file alone, {@code lass.policy} (full, contrast or oracle), {@code lass.label}
 * and {@code lass.threshold}.
 */
public final class LassSampler implements ImageSampler {
    public static final String NAME = "lass";

    private Scene scene;
    private SamplerSettings settings;
    private RenderSession session;
    private int[] bucketCoords;

    /** Registers this sampler with Sunflow (idempotent). */
    public static synchronized void register() {
        if (!PluginRegistry.imageSamplerPlugins.hasType(NAME)) {
            PluginRegistry.imageSamplerPlugins.registerPlugin(NAME, LassSampler.class);
        }
    }

    @Override
    public boolean prepare(Options options, Scene scene, int width, int height) {
        this.scene = scene;
        this.settings = new SamplerSettings(options, width, height);
        String sessionId = options.getString(RenderSession.OPTION, null);
        this.session = sessionId != null ? RenderSession.lookup(sessionId) : sessionFromOptions(options);
        BucketOrder order = BucketOrderFactory.create(settings.bucketOrder);
        int bucketsX = (width + settings.bucketSize - 1) / settings.bucketSize;
        int bucketsY = (height + settings.bucketSize - 1) / settings.bucketSize;
        bucketCoords = session.selectBuckets(order.getBucketSequence(bucketsX, bucketsY), bucketsX, bucketsY);
        UI.printInfo(Module.BCKT, "lass sampler settings:");
        UI.printInfo(Module.BCKT, "  * Resolution:         %dx%d", width, height);
        UI.printInfo(Module.BCKT, "  * Buckets:            %dx%d of %d, %s", bucketsX, bucketsY, settings.bucketSize,
            settings.bucketOrder);
        UI.printInfo(Module.BCKT, "  * Anti-aliasing:      %d -> %d", settings.minDepth, settings.maxDepth);
        UI.printInfo(Module.BCKT, "  * Rays per sample:    %d", settings.samplesPerPoint);
        UI.printInfo(Module.BCKT, "  * Subpixel jitter:    %s", settings.useJitter ? "on" : "off");
        UI.printInfo(Module.BCKT, "  * Refine policy:      %s", session.policyName());
        UI.printInfo(Module.BCKT, "  * Pixel filter:       %s", settings.filterName);
        LearnPlan plan = session.learnPlan();
        if (plan != null) {
            UI.printInfo(Module.BCKT, "  * Learning:           %d patches of %dx%d pixels at full depth first",
                plan.patches(), LearnPatches.SIDE, LearnPatches.SIDE);
        }
        return true;
    }

    private static RenderSession sessionFromOptions(Options options) {
        Policies policy = Policies.parse(options.getString("lass.policy", "contrast"));
        LabelKind label = LabelKind.parse(options.getString("lass.label", "mean"));
        double threshold = options.getFloat("lass.threshold", 0.1f);
        double levelScale = options.getFloat("lass.levelscale", (float) LabelRule.DEFAULT_LEVEL_SCALE);
        return new RenderSession(policy.id(), policy.factory(new LabelRule(label, threshold, levelScale)));
    }

    @Override
    public void render(Display display) {
        SamplerSettings s = settings;
        display.imageBegin(s.imageWidth, s.imageHeight, s.bucketSize);
        int[] samplesPerPixel = new int[s.imageWidth * s.imageHeight];
        RenderCounters total = new RenderCounters(s.levelOf(s.maxStep), s.decisionLevels());
        int threadCount = Math.max(1, scene.getThreads());
        session.started(s, total, samplesPerPixel, threadCount);
        int buckets = bucketCoords.length / 2;
        UI.taskStart("Rendering", 0, buckets);
        long start = System.nanoTime();
        Progress progress = new Progress();
        Throwable failure;
        LearnPlan plan = session.learnPlan();
        if (plan == null) {
            int[] all = new int[buckets];
            for (int b = 0; b < buckets; b++) {
                all[b] = b;
            }
            PatchSamples traced = null;
            int[] reuse = session.reusedPatches();
            if (reuse != null) {
                traced = new PatchSamples();
                List<LearnPatches.Patch> mine = patchesInSelectedBuckets(reuse[0], reuse[1]);
                PhaseResult patches = tracePatches(mine, 0, mine.size(), (q, g, grid) -> { }, traced, null, total,
                    threadCount);
                if (patches.failure != null) {
                    throw new RenderFailure("render failed: " + patches.failure.getMessage(), patches.failure);
                }
            }
            PhaseResult only = runPhase(all, session.policyFactory(), session.observers(), display, samplesPerPixel,
                total, threadCount, progress, traced);
            failure = only.failure;
        } else {
            failure = renderLearning(plan, display, samplesPerPixel, total, threadCount, progress);
        }
        UI.taskStop();
        session.finished(System.nanoTime() - start);
        display.imageEnd();
        if (failure != null) {
            throw new RenderFailure("render failed: " + failure.getMessage(), failure);
        }
    }

    /**
     * The phases of a {@link LearnPlan}: the probe's patches at full depth on the render threads
     * (sequence = position in {@link LearnPatches#spreadOrder}), the budget's decision, the rest of
     * the patches it buys, the learner on this thread (unless the budget sends the render to the
     * rule), then every bucket in bucket order, taking the patches' samples instead of tracing
     * them again.
     */
    private Throwable renderLearning(LearnPlan plan, Display display, int[] samplesPerPixel, RenderCounters total,
                                     int threadCount, Progress progress) {
        SamplerSettings s = settings;
        List<LearnPatches.Patch> patches = LearnPatches.spreadOrder(LearnPatches.choose(s, plan.patches()));
        PatchSamples traced = new PatchSamples();
        // The probe in two steps: its first patches alone stop a learning that plainly cannot pay.
        int early = Math.min(LearnBudget.EARLY_PROBE, patches.size());
        int probe = Math.min(LearnBudget.PROBE, patches.size());
        List<org.lass.grid.SampleGrid> probeGrids = new ArrayList<>();
        PhaseResult full = tracePatches(patches, 0, early, plan.observer(), traced, probeGrids, total, threadCount);
        LearnBudget.Estimate budget = null;
        if (full.failure == null && !stopped()) {
            budget = LearnBudget.decide(geometries(patches, early), probeGrids, plan.rule(), plan.trains(),
                plan.frames(), s, patches.size());
            if (!plan.budgeted() || !budget.plainlyUnpaid()) {
                PhaseResult more = tracePatches(patches, early, probe, plan.observer(), traced, probeGrids, total,
                    threadCount);
                full = new PhaseResult(full.stats.plus(more.stats), more.failure);
                if (more.failure == null) {
                    budget = LearnBudget.decide(geometries(patches, probe), probeGrids, plan.rule(), plan.trains(),
                        plan.frames(), s, patches.size());
                }
            }
            if (!plan.budgeted()) {
                budget = budget.given(patches.size());
            }
            session.budget(budget);
            if (full.failure == null && !budget.fallsBack() && budget.patches() > probe) {
                PhaseResult rest = tracePatches(patches, probe, budget.patches(), plan.observer(), traced, null, total,
                    threadCount);
                full = new PhaseResult(full.stats.plus(rest.stats), rest.failure);
            }
        }
        if (full.failure != null || stopped()) {
            session.learned(full.stats, 0, null);
            return full.failure;
        }
        long t0 = System.nanoTime();
        PolicyFactory learned;
        if (budget.fallsBack()) {
            UI.printInfo(Module.BCKT, "lass: learning would not pay for itself here: the buckets render with the rule");
            learned = Policies.factory("contrast", plan.rule());
        } else {
            try {
                UI.printInfo(Module.BCKT, "lass: learning from %d full-depth patches ...", full.stats.buckets());
                learned = plan.learner().learn(s);
            } catch (Exception | LinkageError e) {
                session.learned(full.stats, System.nanoTime() - t0, null);
                return e;
            }
        }
        long learnNanos = System.nanoTime() - t0;
        int buckets = bucketCoords.length / 2;
        WaveControl control = budget.fallsBack() ? null : plan.learner().waves();
        if (control != null && session.probes() != null) {
            return renderWaves(control, full.stats, learnNanos, display, samplesPerPixel, total, threadCount, progress,
                traced);
        }
        int[] all = new int[buckets];
        for (int b = 0; b < buckets; b++) {
            all[b] = b;
        }
        PhaseResult adaptive = runPhase(all, learned, session.observers(), display, samplesPerPixel, total,
            threadCount, progress, traced);
        session.learned(full.stats, learnNanos, adaptive.stats);
        return adaptive.failure;
    }

    /**
     * The buckets in {@link WaveControl#WAVES} waves of a spread order, each with the policy the
     * control sets from the probes' totals of the waves before it. The totals are summed in bucket
     * order, so the policies, and the image, do not depend on the threads.
     */
    private Throwable renderWaves(WaveControl control, PhaseStats patches, long learnNanos, Display display,
                                  int[] samplesPerPixel, RenderCounters total, int threadCount, Progress progress,
                                  PatchSamples traced) {
        int[][] waves = WaveControl.waves(bucketCoords.length / 2);
        PhaseStats done = null;
        long controlNanos = 0;
        for (int w = 0; w < waves.length; w++) {
            int[] wave = waves[w];
            if (wave.length == 0) {
                continue;
            }
            long c0 = System.nanoTime();
            PolicyFactory policy;
            try {
                policy = control.policy(w, session.probes().totals(), settings);
            } catch (RuntimeException e) {
                session.learned(patches, learnNanos, done);
                return e;
            }
            controlNanos += System.nanoTime() - c0;
            PhaseResult r = runPhase(wave, policy, session.observers(), display, samplesPerPixel, total, threadCount,
                progress, traced);
            done = done == null ? r.stats : done.plus(r.stats);
            if (r.failure != null || stopped()) {
                session.learned(patches, learnNanos + controlNanos, done);
                return r.failure;
            }
        }
        session.learned(patches, learnNanos + controlNanos, done);
        return null;
    }

    /**
     * The waves of a render to a quality as {@link #renderWaves} cuts them, each wave's buckets by
     * position ({@code bx + by * bucketsX}, in the wave's order): what a distributed render's driver
     * hands its tasks, wave by wave.
     */
    public static int[][] waveBuckets(SamplerSettings s) {
        int bucketsX = (s.imageWidth + s.bucketSize - 1) / s.bucketSize;
        int bucketsY = (s.imageHeight + s.bucketSize - 1) / s.bucketSize;
        int[] coords = BucketOrderFactory.create(s.bucketOrder).getBucketSequence(bucketsX, bucketsY);
        int[][] waves = WaveControl.waves(coords.length / 2);
        int[][] positions = new int[waves.length][];
        for (int w = 0; w < waves.length; w++) {
            positions[w] = new int[waves[w].length];
            for (int i = 0; i < waves[w].length; i++) {
                int b = waves[w][i];
                positions[w][i] = coords[2 * b] + coords[2 * b + 1] * bucketsX;
            }
        }
        return positions;
    }

    private long bucketPixels(int b) {
        SamplerSettings s = settings;
        int x0 = bucketCoords[2 * b] * s.bucketSize;
        int y0 = bucketCoords[2 * b + 1] * s.bucketSize;
        return (long) Math.min(s.bucketSize, s.imageWidth - x0) * Math.min(s.bucketSize, s.imageHeight - y0);
    }

    /** The first {@code traced} of a learning render's {@code requested} patches that lie in this render's buckets. */
    private List<LearnPatches.Patch> patchesInSelectedBuckets(int requested, int traced) {
        List<LearnPatches.Patch> all = LearnPatches.spreadOrder(LearnPatches.choose(settings, requested));
        java.util.Set<Long> buckets = new java.util.HashSet<>();
        for (int b = 0; b + 1 < bucketCoords.length; b += 2) {
            buckets.add(PatchSamples.key(bucketCoords[b], bucketCoords[b + 1]));
        }
        List<LearnPatches.Patch> mine = new ArrayList<>();
        for (LearnPatches.Patch p : all.subList(0, Math.min(traced, all.size()))) {
            if (buckets.contains(PatchSamples.key(p.bucketX(), p.bucketY()))) {
                mine.add(p);
            }
        }
        return mine;
    }

    private static List<BucketGeometry> geometries(List<LearnPatches.Patch> patches, int n) {
        List<BucketGeometry> geometries = new ArrayList<>();
        for (int p = 0; p < n; p++) {
            geometries.add(patches.get(p).geometry());
        }
        return geometries;
    }

    private boolean stopped() {
        return session.isCancelled() || UI.taskCanceled() || Thread.currentThread().isInterrupted();
    }

    /**
     * Traces patches [from, to) at full depth on the render threads; each goes to the observer
     * (sequence = its index) and into {@code traced}, and its grid into {@code grids} (when not null).
     */
    private PhaseResult tracePatches(List<LearnPatches.Patch> patches, int from, int to, BucketObserver observer,
                                     PatchSamples traced, List<org.lass.grid.SampleGrid> grids, RenderCounters total,
                                     int threadCount) {
        SamplerSettings s = settings;
        long start = System.nanoTime();
        RenderCounters phase = new RenderCounters(s.levelOf(s.maxStep), s.decisionLevels());
        java.util.concurrent.atomic.AtomicInteger next = new java.util.concurrent.atomic.AtomicInteger(from);
        org.lass.grid.SampleGrid[] byIndex = new org.lass.grid.SampleGrid[to - from];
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
                        LearnPatches.Patch patch = patches.get(p);
                        org.lass.grid.SampleGrid grid = refiner.tracePatch(patch);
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
            grids.addAll(java.util.Arrays.asList(byIndex));
        }
        for (BucketRefiner r : refiners) {
            scene.accumulateStats(r.intersectionState());
            phase.add(r.counters());
        }
        total.add(phase);
        return new PhaseResult(new PhaseStats(to - from, pixels, phase, System.nanoTime() - start), failure[0]);
    }

    /** Indices into the bucket order of the given bucket coordinates (every bucket for null). */
    private static int[] toArray(List<Integer> list) {
        int[] a = new int[list.size()];
        for (int i = 0; i < a.length; i++) {
            a[i] = list.get(i);
        }
        return a;
    }

    private record PhaseResult(PhaseStats stats, Throwable failure) {
    }

    /** Renders the given buckets (indices into the bucket order) on the render threads; returns when all are done. */
    private PhaseResult runPhase(int[] buckets, PolicyFactory policies, List<BucketObserver> observers, Display display,
                                 int[] samplesPerPixel, RenderCounters total, int threadCount, Progress progress,
                                 PatchSamples traced) {
        SamplerSettings s = settings;
        long start = System.nanoTime();
        RenderCounters phase = new RenderCounters(s.levelOf(s.maxStep), s.decisionLevels());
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

    /** A render that could not complete (an observer failed to write, a policy threw). */
    public static final class RenderFailure extends RuntimeException {
        RenderFailure(String message, Throwable cause) {
            super(message, cause);
        }
    }
}
