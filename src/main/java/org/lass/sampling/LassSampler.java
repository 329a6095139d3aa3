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
    public static void register() {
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
        bucketCoords = order.getBucketSequence(bucketsX, bucketsY);
        UI.printInfo(Module.BCKT, "lass sampler settings:");
        UI.printInfo(Module.BCKT, "  * Resolution:         %dx%d", width, height);
        UI.printInfo(Module.BCKT, "  * Buckets:            %dx%d of %d, %s", bucketsX, bucketsY, settings.bucketSize,
            settings.bucketOrder);
        UI.printInfo(Module.BCKT, "  * Anti-aliasing:      %d -> %d", settings.minDepth, settings.maxDepth);
        UI.printInfo(Module.BCKT, "  * Rays per sample:    %d", settings.samplesPerPoint);
        UI.printInfo(Module.BCKT, "  * Subpixel jitter:    %s", settings.useJitter ? "on" : "off");
        UI.printInfo(Module.BCKT, "  * Refine policy:      %s", session.policyName());
        UI.printInfo(Module.BCKT, "  * Pixel filter:       %s", settings.filterName);
        return true;
    }

    private static RenderSession sessionFromOptions(Options options) {
        String policy = options.getString("lass.policy", "contrast");
        LabelKind label = LabelKind.parse(options.getString("lass.label", "mean"));
        double threshold = options.getFloat("lass.threshold", 0.1f);
        double levelScale = options.getFloat("lass.levelscale", (float) LabelRule.DEFAULT_LEVEL_SCALE);
        return new RenderSession(policy, Policies.factory(policy, new LabelRule(label, threshold, levelScale)));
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
        List<Worker> workers = new ArrayList<>();
        Dispatcher dispatcher = new Dispatcher(buckets);
        for (int t = 0; t < threadCount; t++) {
            RefinePolicy policy = session.policyFactory().create(s);
            Worker w = new Worker(t, new BucketRefiner(s, scene, policy, samplesPerPixel, session.replay()), display, dispatcher);
            w.setPriority(scene.getThreadPriority());
            workers.add(w);
            w.start();
        }
        Throwable failure = null;
        for (Worker w : workers) {
            try {
                w.join();
            } catch (InterruptedException e) {
                for (Worker other : workers) {
                    other.interrupt();
                }
                Thread.currentThread().interrupt();
                UI.printError(Module.BCKT, "Bucket processing was interrupted");
            }
            scene.accumulateStats(w.refiner.intersectionState());
            total.add(w.refiner.counters());
            if (failure == null && w.failure != null) {
                failure = w.failure;
            }
        }
        UI.taskStop();
        session.finished(System.nanoTime() - start);
        display.imageEnd();
        if (failure != null) {
            throw new RenderFailure("render failed: " + failure.getMessage(), failure);
        }
    }

    /** Hands out bucket indices in order; stops when cancelled or when a worker failed. */
    private final class Dispatcher {
        private final int buckets;
        private int next;
        private volatile boolean stop;

        Dispatcher(int buckets) {
            this.buckets = buckets;
        }

        synchronized int nextBucket() {
            if (stop || next >= buckets || session.isCancelled() || UI.taskCanceled()) {
                return -1;
            }
            UI.taskUpdate(next);
            return next++;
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
        private volatile Throwable failure;

        Worker(int threadId, BucketRefiner refiner, Display display, Dispatcher dispatcher) {
            super("lass-bucket-" + threadId);
            this.threadId = threadId;
            this.refiner = refiner;
            this.display = display;
            this.dispatcher = dispatcher;
        }

        @Override
        public void run() {
            try {
                for (int b; !isInterrupted() && (b = dispatcher.nextBucket()) >= 0; ) {
                    refiner.renderBucket(display, bucketCoords[2 * b], bucketCoords[2 * b + 1], b, threadId,
                        session.observers());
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
