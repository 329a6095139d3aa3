package org.lass.sampling;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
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
 *
 * <p>It reads the settings and picks the session; the buckets render in phases on the render
 * threads ({@link BucketPhases}): one phase of every bucket, or a learning render's patches and
 * learning first ({@link LearningPhase}), and for a render to a quality the buckets in waves
 * ({@link WavePhase}).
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
        String sessionId = options.getString(RenderSession.OPTION, null);
        this.session = sessionId != null ? RenderSession.lookup(sessionId) : sessionFromOptions(options);
        this.settings = new SamplerSettings(options, width, height, session.sunflowCoverage());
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
        RenderSession session = new RenderSession(policy.id(), policy.factory(new LabelRule(label, threshold, levelScale)));
        return policy == Policies.CONTRAST ? session.withSunflowCoverage() : session;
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
        BucketPhases phases = new BucketPhases(s, scene, session, bucketCoords, display, samplesPerPixel, total,
            threadCount);
        Throwable failure;
        LearnPlan plan = session.learnPlan();
        if (plan == null) {
            PatchSamples traced = null;
            int[] reuse = session.reusedPatches();
            if (reuse != null) {
                traced = new PatchSamples();
                List<Patch> mine = patchesInSelectedBuckets(reuse[0], reuse[1]);
                BucketPhases.PhaseResult patches = phases.tracePatches(mine, 0, mine.size(), (q, g, grid) -> { },
                    traced, null);
                if (patches.failure() != null) {
                    throw new RenderFailure("render failed: " + patches.failure().getMessage(), patches.failure());
                }
            }
            failure = phases.runPhase(phases.allBuckets(), session.policyFactory(), traced).failure();
        } else {
            failure = LearningPhase.render(plan, phases);
        }
        UI.taskStop();
        session.finished(System.nanoTime() - start);
        display.imageEnd();
        if (failure != null) {
            throw new RenderFailure("render failed: " + failure.getMessage(), failure);
        }
    }

    /**
     * The waves of a render to a quality, each wave's buckets by position ({@code bx + by *
     * bucketsX}, in the wave's order): what a distributed render's driver hands its tasks, wave by
     * wave ({@link WavePhase#waveBuckets}).
     */
    public static int[][] waveBuckets(SamplerSettings s) {
        return WavePhase.waveBuckets(s);
    }

    /** The first {@code traced} of a learning render's {@code requested} patches that lie in this render's buckets. */
    private List<Patch> patchesInSelectedBuckets(int requested, int traced) {
        List<Patch> all = LearnPatches.spreadOrder(LearnPatches.choose(settings, requested));
        Set<Long> buckets = new HashSet<>();
        for (int b = 0; b + 1 < bucketCoords.length; b += 2) {
            buckets.add(PatchSamples.key(bucketCoords[b], bucketCoords[b + 1]));
        }
        List<Patch> mine = new ArrayList<>();
        for (Patch p : all.subList(0, Math.min(traced, all.size()))) {
            if (buckets.contains(PatchSamples.key(p.bucketX(), p.bucketY()))) {
                mine.add(p);
            }
        }
        return mine;
    }

    /** A render that could not complete (an observer failed to write, a policy threw). */
    public static final class RenderFailure extends RuntimeException {
        RenderFailure(String message, Throwable cause) {
            super(message, cause);
        }
    }
}
