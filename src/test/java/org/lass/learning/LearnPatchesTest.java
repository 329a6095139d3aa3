package org.lass.learning;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.lass.features.FeatureExtractor;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.grid.Node;
import org.lass.grid.SampleGrid;
import org.lass.sampling.BucketGeometry;
import org.lass.sampling.ContrastPolicy;
import org.lass.sampling.FullDepthStore;
import org.lass.sampling.FullPolicy;
import org.lass.sampling.Patch;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.RenderSession;
import org.lass.sampling.SamplerSettings;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.SceneLoader;
import org.lass.testkit.ProjectDir;
import org.lass.testkit.SessionRender;
import org.sunflow.core.Options;

/**
 * The learning patches: where they lie (inside one bucket, aligned to its coarsest nodes, apart),
 * that their samples and context features are the bucket's own, and that a render that learns
 * ends with full-depth pixels in its patches and the learned policy's pixels elsewhere.
 */
@Timeout(value = 180, unit = TimeUnit.SECONDS)
class LearnPatchesTest {
    private static final Path PROJECT = ProjectDir.path();
    private static final int W = 80;
    private static final int H = 48;

    private static SamplerSettings settings(int width, int height, int aaMin, int aaMax, String filter, int bucket) {
        Options options = new Options();
        options.addInteger("aa.min", aaMin);
        options.addInteger("aa.max", aaMax);
        options.addString("filter", filter);
        options.addInteger("bucket.size", bucket);
        return new SamplerSettings(options, width, height);
    }

    @ParameterizedTest(name = "{0}x{1} aa {2} {3} {4} bucket {5}")
    @CsvSource({"400, 225, 0, 2, gaussian, 32", "800, 450, 0, 2, box, 32", "96, 64, 0, 2, gaussian, 16",
        "400, 225, -1, 2, mitchell, 32", "300, 200, 1, 3, triangle, 64", "333, 111, 0, 1, gaussian, 24"})
    void patchesLieInsideOneBucketAlignedAndApart(int width, int height, int aaMin, int aaMax, String filter,
                                                  int bucket) {
        SamplerSettings s = settings(width, height, aaMin, aaMax, filter, bucket);
        int count = LearnPatches.defaultCount(width, height);
        List<Patch> patches = LearnPatches.choose(s, count);
        assertEquals(patches, LearnPatches.choose(s, count), "the same layout every time");
        // The lattice's share of the cells that hold one: within 15% of the count asked for, or all of them.
        int cells = LearnPatches.choose(s, Integer.MAX_VALUE).size();
        assertTrue(count >= cells ? patches.size() == cells : Math.abs(patches.size() - count) <= 0.15 * count,
            patches.size() + " of " + count + " (" + cells + " cells hold one)");
        Set<Integer> pixels = new HashSet<>();
        Set<Integer> buckets = new HashSet<>();
        int size = s.bucketSize;
        for (Patch p : patches) {
            BucketGeometry g = p.geometry();
            int bx0 = p.bucketX() * size;
            int by0 = p.bucketY() * size;
            int bw = Math.min(size, width - bx0);
            int bh = Math.min(size, height - by0);
            assertTrue(g.x0() >= bx0 && g.y0() >= by0 && g.x0() + g.width() <= bx0 + bw && g.y0() + g.height() <= by0 + bh,
                "patch " + p + " inside its bucket");
            // Its grid is a piece of the bucket's, on the bucket's coarsest nodes.
            int bucketGrid = (bw * s.subpixelsPerPixel + 2 * s.filterBorder + s.maxStep - 1) / s.maxStep * s.maxStep + 1;
            int bucketGridH = (bh * s.subpixelsPerPixel + 2 * s.filterBorder + s.maxStep - 1) / s.maxStep * s.maxStep + 1;
            assertTrue(p.offsetX() >= 0 && p.offsetY() >= 0 && p.offsetX() % s.maxStep == 0 && p.offsetY() % s.maxStep == 0,
                "aligned " + p);
            assertTrue(p.offsetX() + g.gridWidth() <= bucketGrid && p.offsetY() + g.gridHeight() <= bucketGridH,
                "inside the bucket's grid " + p);
            assertEquals(bx0 * s.subpixelsPerPixel - s.filterBorder + p.offsetX(), p.originX());
            assertEquals(by0 * s.subpixelsPerPixel - s.filterBorder + p.offsetY(), p.originY());
            // The window holds the patch's pixels and their filter footprint.
            assertTrue(g.windowX0() <= g.gridXOfPixel(0) - s.filterBorder
                && g.windowX1() >= g.gridXOfPixel(g.width()) + s.filterBorder - 1, "window " + g);
            assertTrue(g.windowX0() >= 2 * s.maxStep && g.windowX1() <= g.gridWidth() - 1 - 2 * s.maxStep, "margin " + g);
            for (int y = g.y0(); y < g.y0() + g.height(); y++) {
                for (int x = g.x0(); x < g.x0() + g.width(); x++) {
                    assertTrue(pixels.add(x + y * width), "pixel " + x + "," + y + " in two patches");
                }
            }
            buckets.add(p.bucketX() + p.bucketY() * 10_000);
        }
        // Spread: no bucket holds more than the cells it has.
        assertTrue(buckets.size() * 4 >= patches.size(), buckets.size() + " buckets hold " + patches.size());
    }

    @Test
    void defaultCountFollowsTheShareWithinItsBounds() {
        assertEquals(LearnPatches.MIN_PATCHES, LearnPatches.defaultCount(320, 180));
        assertEquals(42, LearnPatches.defaultCount(400, 225));
        assertEquals(LearnPatches.MAX_PATCHES, LearnPatches.defaultCount(1920, 1080));
        assertEquals(2, LearnPatches.count(16, 16, 0.01));
    }

    /** A render's patches, as its plan's observer saw them. */
    private record Seen(BucketGeometry geometry, SampleGrid grid) {
    }

    /**
     * A plan of {@code patches} given (growing up to {@code cap}) whose observer keeps each patch in
     * {@code seen}; the label rule is the default --learn's (the learners here ignore it).
     */
    private static LearnPlan recording(int patches, int cap, Map<Integer, Seen> seen, Learner learner) {
        return new LearnPlan(patches, new org.lass.features.LabelRule(org.lass.features.LabelKind.MEAN, 0.05,
            org.lass.features.LabelRule.DEFAULT_LEVEL_SCALE), true, 1, false, (sequence, geometry, g) ->
            seen.put(sequence, new Seen(geometry, g)), learner, cap);
    }

    private static CapturingDisplay render(LoadedScene scene, RenderSession session) {
        return render(scene, session, W, H);
    }

    private static CapturingDisplay render(LoadedScene scene, RenderSession session, int width, int height) {
        return SessionRender.render(scene, session, new RenderOptions().resolution(width, height).antiAliasing(0, 2).threads(2));
    }

    /** The size of the tests that stop or grow the patches. */
    private static final int WIDE_W = 192;
    private static final int WIDE_H = 96;
    private static LoadedScene wideScene;
    private static int[][] wide;

    private static synchronized LoadedScene wideScene() {
        if (wideScene == null) {
            wideScene = SceneLoader.load(PROJECT.resolve("scenes/gumbo_teapot.sc"));
        }
        return wideScene;
    }

    /** Full depth's and the rule's pixels at that size, rendered once for the tests that compare with both. */
    private static synchronized int[][] wide() {
        if (wide == null) {
            LoadedScene scene = wideScene();
            wide = new int[][] {bytes(render(scene, new RenderSession("full", s -> new FullPolicy()), WIDE_W, WIDE_H)),
                bytes(render(scene, new RenderSession("contrast", s -> new ContrastPolicy()), WIDE_W, WIDE_H))};
        }
        return wide;
    }

    private static int[] bytes(CapturingDisplay d) {
        return d.toWrittenImage().toDisplayImage().getRGB(0, 0, d.width(), d.height(), null, 0, d.width());
    }

    @Test
    void patchSamplesAndFeaturesAreTheBucketsAndTheImageIsFullInPatchesAndTheRuleElsewhere() {
        LoadedScene scene = SceneLoader.load(PROJECT.resolve("scenes/gumbo_teapot.sc"));
        FullDepthStore store = new FullDepthStore();
        int[] full = bytes(render(scene, new RenderSession("full", s -> new FullPolicy()).addObserver(store)));
        RenderSession rule = new RenderSession("contrast", s -> new ContrastPolicy());
        int[] contrast = bytes(render(scene, rule));
        Map<Integer, Seen> seen = new ConcurrentHashMap<>();
        SamplerSettings[] grid = new SamplerSettings[1];
        LearnPlan plan = recording(20, 20, seen, s -> {
            grid[0] = s;
            return ss -> new ContrastPolicy();
        });
        RenderSession learning = new RenderSession("learning", s -> new FullPolicy()).learnFirst(plan);
        int[] learned = bytes(render(scene, learning));
        SamplerSettings s = grid[0];
        List<Patch> patches = LearnPatches.spreadOrder(LearnPatches.choose(s, 20));
        assertEquals(patches.size(), seen.size());
        FeatureSchema schema = FeatureSchema.of(FeatureSet.CONTEXT);
        FeatureExtractor inPatch = new FeatureExtractor(schema);
        FeatureExtractor inBucket = new FeatureExtractor(schema);
        double[] a = new double[schema.size()];
        double[] b = new double[schema.size()];
        Node pn = new Node();
        Node bn = new Node();
        int nodes = 0;
        for (int k = 0; k < patches.size(); k++) {
            Patch p = patches.get(k);
            Seen one = seen.get(k);
            assertEquals(p.geometry(), one.geometry());
            SampleGrid bucket = store.get(p.bucketX() * s.bucketSize, p.bucketY() * s.bucketSize);
            BucketGeometry g = p.geometry();
            for (int y = 0; y < one.grid().height; y++) {
                for (int x = 0; x < one.grid().width; x++) {
                    int i = one.grid().index(x, y);
                    if (one.grid().isSampled(i)) {
                        int j = bucket.index(x + p.offsetX(), y + p.offsetY());
                        assertEquals(Float.floatToIntBits(bucket.red[j]), Float.floatToIntBits(one.grid().red[i]),
                            "patch " + k + " sample " + x + "," + y);
                        assertEquals(Float.floatToIntBits(bucket.blue[j]), Float.floatToIntBits(one.grid().blue[i]));
                    }
                }
            }
            assertEquals(-1, g.firstUnsampledInWindow(one.grid()), "the window is at full depth");
            // Every node of the window: the same features as the same node of the bucket's grid.
            for (int step = s.maxStep; step > s.minStep; step >>= 1) {
                for (int y = g.windowY0(); y < g.windowY1(); y += step) {
                    for (int x = g.windowX0(); x < g.windowX1(); x += step) {
                        int level = s.levelOf(step);
                        inPatch.extract(pn.set(one.grid(), x, y, step, level, s.topThreshold).topStep(s.maxStep), a);
                        inBucket.extract(bn.set(bucket, x + p.offsetX(), y + p.offsetY(), step, level, s.topThreshold)
                            .topStep(s.maxStep), b);
                        assertArrayEquals(b, a, "patch " + k + " node " + x + "," + y + " step " + step);
                        nodes++;
                    }
                }
            }
        }
        assertTrue(nodes > 1000, nodes + " nodes compared");
        int away = assertFullInPatchesRuleAway(full, contrast, learned, patches, W, H);
        assertTrue(away > W * H / 8, away + " pixels away from the patches");
        // No sample is traced twice: the buckets take the patches' samples instead of tracing them, so they trace
        // fewer than the rule alone, and the whole render (patches included) at least as many.
        long buckets = learning.adaptivePhase().counters().samplesTaken;
        long all = learning.counters().samplesTaken;
        assertEquals(all, buckets + learning.fullDepthPhase().counters().samplesTaken);
        assertTrue(buckets < rule.counters().samplesTaken, buckets + " vs the rule's " + rule.counters().samplesTaken);
        assertTrue(all > rule.counters().samplesTaken, all + " vs the rule's " + rule.counters().samplesTaken);
    }

    /**
     * A learner that cannot win after the first third of the patches: the render traces those and no
     * more, asks once, and the rule renders every other pixel (the traced patches end at full depth,
     * as always).
     */
    @Test
    void aLearnerThatCannotWinStopsThePatchesAndTheRuleRendersTheRest() {
        int w = WIDE_W;
        int h = WIDE_H;
        LoadedScene scene = wideScene();
        int[] full = wide()[0];
        int[] contrast = wide()[1];
        Map<Integer, Seen> seen = new ConcurrentHashMap<>();
        SamplerSettings[] grid = new SamplerSettings[1];
        int[] asked = new int[1];
        LearnPlan plan = recording(48, 48, seen, new Learner() {
                @Override
                public PolicyFactory learn(SamplerSettings s) {
                    return ss -> new ContrastPolicy();
                }

                @Override
                public boolean cannotWin(SamplerSettings s) {
                    grid[0] = s;
                    asked[0]++;
                    return true;
                }
            });
        int[] learned = bytes(render(scene, new RenderSession("learning", s -> new FullPolicy()).learnFirst(plan), w, h));
        assertEquals(1, asked[0], "asked once");
        List<Patch> all = LearnPatches.spreadOrder(LearnPatches.choose(grid[0], 48));
        int check = (int) Math.round(all.size() * LearningPhase.EARLY_SHARE);
        assertTrue(check > LearnBudget.PROBE && check < all.size(), check + " of " + all.size());
        assertEquals(check, seen.size(), "the patches traced before the check, and no more");
        int away = assertFullInPatchesRuleAway(full, contrast, learned, all.subList(0, check), w, h);
        assertTrue(away > w * h / 2, away + " pixels away from the patches");
    }

    /**
     * A learner whose match's aim asks for more patches after the early check: the render traces
     * that many (the planned ones first, in their own order, then the grown lattice's), no more than
     * the plan's cap, and the image is full depth in every one of them and the rule's elsewhere.
     */
    @ParameterizedTest(name = "asks for {0}")
    @CsvSource({"44, 44", "200, 60"})
    void aLearnerThatAsksForMorePatchesGetsThemUpToTheCap(int asked, int traced) {
        int w = WIDE_W;
        int h = WIDE_H;
        int planned = 32;
        int cap = 60;
        LoadedScene scene = wideScene();
        int[] full = wide()[0];
        int[] contrast = wide()[1];
        Map<Integer, Seen> seen = new ConcurrentHashMap<>();
        SamplerSettings[] grid = new SamplerSettings[1];
        LearnPlan plan = recording(planned, cap, seen, new Learner() {
                @Override
                public PolicyFactory learn(SamplerSettings s) {
                    return ss -> new ContrastPolicy();
                }

                @Override
                public int aimPatches(SamplerSettings s, LearnBudget.Estimate budget) {
                    grid[0] = s;
                    return asked;
                }
            });
        RenderSession session = new RenderSession("learning", s -> new FullPolicy()).learnFirst(plan);
        int[] learned = bytes(render(scene, session, w, h));
        List<Patch> all = LearnPatches.grownOrder(grid[0],
            LearnPatches.spreadOrder(LearnPatches.choose(grid[0], planned)), cap);
        assertTrue(all.size() >= cap, all.size() + " patches to grow into");
        assertEquals(traced, seen.size(), "the patches traced");
        assertEquals(traced, plan.budget().patches());
        assertEquals(planned, plan.budget().bought(), "what the allowance bought");
        for (int k = 0; k < traced; k++) {
            assertEquals(all.get(k).geometry(), seen.get(k).geometry(), "patch " + k + " in the grown order");
        }
        int away = assertFullInPatchesRuleAway(full, contrast, learned, all.subList(0, traced), w, h);
        assertTrue(away > w * h / 4, away + " pixels away from the patches");
    }

    @Test
    void grownPatchesKeepThePlannedOnesFirstAndRepeatNone() {
        SamplerSettings s = settings(800, 450, 0, 2, "gaussian", 32);
        List<Patch> planned = LearnPatches.spreadOrder(LearnPatches.choose(s, 96));
        List<Patch> grown = LearnPatches.grownOrder(s, planned, 300);
        assertEquals(planned, grown.subList(0, planned.size()), "the planned patches, in their order, first");
        assertEquals(grown.size(), new HashSet<>(grown).size(), "no patch twice");
        // The grown lattice's share, less what it shares with the planned one: near the cap, never above it by much.
        assertTrue(grown.size() >= 300 * 0.85 && grown.size() <= 96 + 300 * 1.15, grown.size() + " patches");
        assertEquals(planned, LearnPatches.grownOrder(s, planned, planned.size()), "no growth at the planned count");
    }

    @Test
    void theAimedCapKeepsThePatchGridsWithinTheirMemory() {
        for (int aaMax = 2; aaMax <= 4; aaMax++) {
            SamplerSettings s = settings(1920, 1080, 0, aaMax, "gaussian", 32);
            // A patch's grid does not depend on the image's size: one of a small image's (all its cells, no lattice).
            BucketGeometry g = LearnPatches.choose(settings(64, 64, 0, aaMax, "gaussian", 32), Integer.MAX_VALUE).get(0)
                .geometry();
            long bytes = (long) g.gridWidth() * g.gridHeight() * SampleGrid.BYTES_PER_POINT;
            int cap = LearnPatches.aimedCap(s, 96);
            assertTrue(cap <= LearnPatches.MAX_AIMED_PATCHES && cap >= 96, cap + " at aa 0 " + aaMax);
            // Within the memory, or at the planned count; and as many as the memory holds, up to the most.
            assertTrue(cap == 96 || cap * bytes <= LearnPatches.AIMED_PATCH_BYTES, cap + " grids of " + bytes + " bytes");
            assertTrue(cap == LearnPatches.MAX_AIMED_PATCHES || (cap + 1) * bytes > LearnPatches.AIMED_PATCH_BYTES
                || cap == 96, cap + " grids of " + bytes + " bytes at aa 0 " + aaMax);
        }
        assertEquals(LearnPatches.MAX_AIMED_PATCHES, LearnPatches.aimedCap(settings(1920, 1080, 0, 2, "gaussian", 32), 96));
        assertEquals(600, LearnPatches.aimedCap(settings(1920, 1080, 0, 4, "gaussian", 32), 600),
            "never below the planned count");
    }

    /**
     * The patches' pixels of {@code learned} are full depth's; pixels beyond the gaussian's footprint
     * of every patch's full-depth points (more than 3 away) are the rule's. Returns how many of those.
     */
    private static int assertFullInPatchesRuleAway(int[] full, int[] contrast, int[] learned,
                                                   List<Patch> patches, int w, int h) {
        int inPatches = 0;
        int away = 0;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int distance = Integer.MAX_VALUE;
                for (Patch p : patches) {
                    distance = Math.min(distance, p.distance(x, y));
                }
                int i = x + y * w;
                if (distance == 0) {
                    assertEquals(full[i], learned[i], "patch pixel " + x + "," + y);
                    inPatches++;
                } else if (distance > 3) {
                    assertEquals(contrast[i], learned[i], "pixel " + x + "," + y);
                    away++;
                }
            }
        }
        assertEquals(patches.size() * LearnPatches.SIDE * LearnPatches.SIDE, inPatches);
        return away;
    }
}
