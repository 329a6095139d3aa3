package org.lass.sampling;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.function.Function;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.sunflow.PluginRegistry;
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
 * threads ({@link BucketPhases}): one phase of every bucket, or the phases of the session's
 * {@link RenderPlan} (a learning render's patches and learning first, then the buckets, for a
 * render to a quality in waves: {@code learning.LearningPhase}).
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
        int bucketsX = (width + settings.bucketSize - 1) / settings.bucketSize;
        int bucketsY = (height + settings.bucketSize - 1) / settings.bucketSize;
        bucketCoords = session.selectBuckets(bucketOrder(settings), bucketsX, bucketsY);
        UI.printInfo(Module.BCKT, "lass sampler settings:");
        UI.printInfo(Module.BCKT, "  * Resolution:         %dx%d", width, height);
        UI.printInfo(Module.BCKT, "  * Buckets:            %dx%d of %d, %s", bucketsX, bucketsY, settings.bucketSize,
            settings.bucketOrder);
        UI.printInfo(Module.BCKT, "  * Anti-aliasing:      %d -> %d", settings.minDepth, settings.maxDepth);
        UI.printInfo(Module.BCKT, "  * Rays per sample:    %d", settings.samplesPerPoint);
        UI.printInfo(Module.BCKT, "  * Subpixel jitter:    %s", settings.useJitter ? "on" : "off");
        UI.printInfo(Module.BCKT, "  * Refine policy:      %s", session.policyName());
        UI.printInfo(Module.BCKT, "  * Pixel filter:       %s", settings.filterName);
        RenderPlan plan = session.learnPlan();
        if (plan != null) {
            UI.printInfo(Module.BCKT, "  * Learning:           %s", plan.describe());
        }
        return true;
    }

    private static RenderSession sessionFromOptions(Options options) {
        Policies policy = Policies.parse(options.getString("lass.policy", Policies.CONTRAST.toString()));
        LabelKind label = LabelKind.parse(options.getString("lass.label", LabelRule.DEFAULT_KIND_NAME));
        double threshold = options.getFloat("lass.threshold", (float) LabelRule.DEFAULT_THRESHOLD);
        double levelScale = options.getFloat("lass.levelscale", (float) LabelRule.DEFAULT_LEVEL_SCALE);
        return RenderSession.builtIn(policy, new LabelRule(label, threshold, levelScale));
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
        RenderPlan plan = session.learnPlan();
        if (plan == null) {
            PatchSamples traced = null;
            Function<SamplerSettings, List<Patch>> reuse = session.reusedPatches();
            if (reuse != null) {
                traced = new PatchSamples();
                List<Patch> mine = inSelectedBuckets(reuse.apply(settings));
                BucketPhases.PhaseResult patches = phases.tracePatches(mine, 0, mine.size(), (q, g, grid) -> { },
                    traced, null);
                if (patches.failure() != null) {
                    throw new RenderFailure("render failed: " + patches.failure().getMessage(), patches.failure());
                }
            }
            failure = phases.runPhase(phases.allBuckets(), session.policyFactory(), traced).failure();
        } else {
            failure = plan.render(phases);
        }
        UI.taskStop();
        session.finished(System.nanoTime() - start);
        display.imageEnd();
        if (failure != null) {
            throw new RenderFailure("render failed: " + failure.getMessage(), failure);
        }
    }

    /**
     * The buckets of an image in Sunflow's bucket order for these settings, as {@code x, y} pairs of
     * bucket coordinates: the order a render's buckets, and a quality render's waves, follow.
     */
    public static int[] bucketOrder(SamplerSettings s) {
        int bucketsX = (s.imageWidth + s.bucketSize - 1) / s.bucketSize;
        int bucketsY = (s.imageHeight + s.bucketSize - 1) / s.bucketSize;
        return BucketOrderFactory.create(s.bucketOrder).getBucketSequence(bucketsX, bucketsY);
    }

    /** The patches of {@code all} (in their order) that lie in this render's buckets. */
    private List<Patch> inSelectedBuckets(List<Patch> all) {
        Set<Long> buckets = new HashSet<>();
        for (int b = 0; b + 1 < bucketCoords.length; b += 2) {
            buckets.add(PatchSamples.key(bucketCoords[b], bucketCoords[b + 1]));
        }
        List<Patch> mine = new ArrayList<>();
        for (Patch p : all) {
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
