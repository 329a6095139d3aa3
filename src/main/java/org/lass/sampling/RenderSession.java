package org.lass.sampling;

import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicLong;
import org.lass.features.LabelRule;

/**
 * What lass's sampler needs beyond Sunflow's options (the policy, observers) and what it hands
 * back (counters, samples per pixel). Sunflow builds samplers by name with no arguments, so a
 * session is registered here and found through the option {@value #OPTION}.
 */
public final class RenderSession {
    public static final String OPTION = "lass.session";

    private static final Map<String, RenderSession> REGISTRY = new ConcurrentHashMap<>();
    private static final AtomicLong NEXT_ID = new AtomicLong(1);

    private final String id;
    private volatile PolicyFactory policyFactory;
    private final String policyName;
    private final List<BucketObserver> observers = new CopyOnWriteArrayList<>();
    private volatile boolean cancelled;
    private volatile FullDepthStore replay;
    private volatile SamplerSettings settings;
    private volatile RenderCounters counters;
    private volatile int[] samplesPerPixel;
    private volatile long renderNanos;
    private volatile int threads;
    private volatile RenderPlan learnPlan;
    private volatile QualityProbes probes;
    private volatile PhaseStats fullDepthPhase;
    private volatile java.util.function.Function<SamplerSettings, List<Patch>> reusePatches;
    private volatile PhaseStats adaptivePhase;
    private volatile long learnNanos;
    private volatile boolean[] bucketMask;
    private volatile int maskBucketsX;
    private volatile int maskBucketsY;
    private volatile boolean sunflowCoverage;

    public RenderSession(String policyName, PolicyFactory policyFactory) {
        this.id = "session-" + NEXT_ID.getAndIncrement();
        this.policyName = policyName;
        this.policyFactory = policyFactory;
    }

    /**
     * A session of a built-in policy under its own name; the contrast policy's renders with
     * Sunflow's coverage ({@link #withSunflowCoverage}), as its promise is Sunflow's bytes.
     */
    public static RenderSession builtIn(Policies policy, LabelRule rule) {
        RenderSession session = new RenderSession(policy.id(), policy.factory(rule));
        return policy == Policies.CONTRAST ? session.withSunflowCoverage() : session;
    }

    /**
     * Renders as Sunflow's sampler does down to a filled point's coverage when it is traced ({@link
     * SamplerSettings#sunflowCoverage}): for the contrast policy alone, whose promise is Sunflow's bytes.
     */
    public RenderSession withSunflowCoverage() {
        this.sunflowCoverage = true;
        return this;
    }

    boolean sunflowCoverage() {
        return sunflowCoverage;
    }

    /** Makes the session visible to samplers; pass {@link #id()} as the option {@value #OPTION}. */
    public RenderSession register() {
        REGISTRY.put(id, this);
        return this;
    }

    public void unregister() {
        REGISTRY.remove(id);
    }

    static RenderSession lookup(String id) {
        RenderSession s = REGISTRY.get(id);
        if (s == null) {
            throw new IllegalStateException("no lass render session '" + id + "' is registered");
        }
        return s;
    }

    public String id() {
        return id;
    }

    public String policyName() {
        return policyName;
    }

    PolicyFactory policyFactory() {
        return policyFactory;
    }

    /**
     * Renders with {@code policy} instead of the session's own, before the render starts: a wave of
     * a render to a quality on Spark, whose task is sent the wave's policy (the name stays).
     */
    public RenderSession renderWith(PolicyFactory policy) {
        this.policyFactory = java.util.Objects.requireNonNull(policy, "policy");
        return this;
    }

    public RenderSession addObserver(BucketObserver observer) {
        observers.add(observer);
        return this;
    }

    List<BucketObserver> observers() {
        return observers;
    }

    /** Replays samples from a recorded full-depth pass instead of tracing them (see {@link FullDepthStore}). */
    public RenderSession replayFrom(FullDepthStore store) {
        this.replay = store;
        return this;
    }

    FullDepthStore replay() {
        return replay;
    }

    /**
     * Renders in the plan's phases instead of one (a render that learns: its patches at full depth,
     * its learning, then the rest with the learned policy).
     */
    public RenderSession learnFirst(RenderPlan plan) {
        this.learnPlan = plan;
        return this;
    }

    /** The buckets measure their error at these probes' points (not the patches, which are full depth). */
    public RenderSession probing(QualityProbes probes) {
        this.probes = probes;
        return this;
    }

    /** The probes, or null. */
    public QualityProbes probes() {
        return probes;
    }

    /**
     * Renders only the buckets marked in {@code mask} (index {@code bx + by * bucketsX}), in the
     * bucket order, with the rest of the image left empty: a part of a frame, as a Spark task
     * renders it, or one bucket, as the preview's pixel inspector replays it. Each bucket traces its
     * own filter border and a sample depends on its grid point alone, so its pixels and nodes equal
     * the whole render's.
     */
    public RenderSession onlyBuckets(int bucketsX, int bucketsY, boolean[] mask) {
        if (mask.length != bucketsX * bucketsY) {
            throw new IllegalArgumentException("bucket mask of " + mask.length + " for " + bucketsX + "x" + bucketsY);
        }
        this.maskBucketsX = bucketsX;
        this.maskBucketsY = bucketsY;
        this.bucketMask = mask.clone();
        return this;
    }

    /** Keeps from a bucket sequence ({@code x, y} pairs) only the buckets of {@link #onlyBuckets}. */
    int[] selectBuckets(int[] coords, int bucketsX, int bucketsY) {
        boolean[] mask = bucketMask;
        if (mask == null) {
            return coords;
        }
        if (bucketsX != maskBucketsX || bucketsY != maskBucketsY) {
            throw new IllegalStateException("this render has " + bucketsX + "x" + bucketsY + " buckets, the task was cut"
                + " for " + maskBucketsX + "x" + maskBucketsY);
        }
        int kept = 0;
        int[] out = new int[coords.length];
        for (int i = 0; i + 1 < coords.length; i += 2) {
            if (mask[coords[i] + coords[i + 1] * bucketsX]) {
                out[kept++] = coords[i];
                out[kept++] = coords[i + 1];
            }
        }
        return java.util.Arrays.copyOf(out, kept);
    }

    /** The learning plan, or null for a one-phase render. */
    public RenderPlan learnPlan() {
        return learnPlan;
    }

    /**
     * What a plan's phases did ({@link RenderPlan#render}): the full-depth patches, the learning's
     * wall time between them, the buckets after it (null when it did not get there).
     */
    public void learned(PhaseStats fullDepth, long learnNanos, PhaseStats adaptive) {
        this.fullDepthPhase = fullDepth;
        this.learnNanos = learnNanos;
        this.adaptivePhase = adaptive;
    }

    /**
     * Renders a learning render's buckets without its learning (a task of {@code lass spark
     * --learn}): the patches {@code traced} gives for the render's settings (the local render's
     * first ones, {@code learning.LearnPatches#traced}) that lie in the selected buckets are traced
     * first, and the buckets take their samples, as the local render's do.
     */
    public RenderSession reusePatches(java.util.function.Function<SamplerSettings, List<Patch>> traced) {
        this.reusePatches = java.util.Objects.requireNonNull(traced, "traced");
        return this;
    }

    /** {@link #reusePatches}' patches, or null. */
    java.util.function.Function<SamplerSettings, List<Patch>> reusedPatches() {
        return reusePatches;
    }

    /** A learning render's first phase (full-depth patches), or null. */
    public PhaseStats fullDepthPhase() {
        return fullDepthPhase;
    }

    /** A learning render's second phase (the buckets rendered with the learned policy), or null. */
    public PhaseStats adaptivePhase() {
        return adaptivePhase;
    }

    /** Wall time of a learning render's learner (training), between the phases. */
    public long learnNanos() {
        return learnNanos;
    }

    /** Asks a running render to stop after its current buckets. */
    public void cancel() {
        cancelled = true;
    }

    public boolean isCancelled() {
        return cancelled;
    }

    void started(SamplerSettings settings, RenderCounters counters, int[] samplesPerPixel, int threads) {
        this.threads = threads;
        this.settings = settings;
        this.counters = counters;
        this.samplesPerPixel = samplesPerPixel;
    }

    void finished(long nanos) {
        this.renderNanos = nanos;
    }

    /** The grid settings of the last render, or null before one started. */
    public SamplerSettings settings() {
        return settings;
    }

    public RenderCounters counters() {
        return counters;
    }

    /** Primary samples (eye rays) whose grid point lies in each pixel, row-major; null before a render. */
    public int[] samplesPerPixel() {
        return samplesPerPixel;
    }

    /** Render threads of the last render. */
    public int threads() {
        return threads;
    }

    /** Share of the render threads' time spent deciding (policy time over wall time times threads). */
    public double policyShare() {
        RenderCounters c = counters;
        if (c == null || renderNanos <= 0) {
            return Double.NaN;
        }
        return (double) c.policyNanos / ((double) renderNanos * Math.max(1, threads));
    }

    public long renderNanos() {
        return renderNanos;
    }

    /** Primary samples (eye rays) per image pixel, filter border included, as Sunflow counts eye rays. */
    public double primarySamplesPerPixel() {
        SamplerSettings s = settings;
        RenderCounters c = counters;
        if (s == null || c == null) {
            return 0;
        }
        return (double) c.samplesTaken * s.samplesPerPoint / ((double) s.imageWidth * s.imageHeight);
    }
}
