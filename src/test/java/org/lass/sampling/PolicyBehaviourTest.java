package org.lass.sampling;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.features.NodeLabel;
import org.lass.grid.Node;
import org.lass.grid.SampleGrid;
import org.lass.learning.TrainingObserver;
import org.sunflow.SunflowAPI;

/** Sample counts, the oracle's contract, replays and training streams on a small scene. */
class PolicyBehaviourTest {
    private static final int W = 45;
    private static final int H = 37;

    @BeforeAll
    static void registerSampler() {
        LassSampler.register();
    }

    private static RenderSession render(SunflowAPI api, RenderSession session, int min, int max, String filter,
                                        int threads) {
        session.register();
        try {
            TestScenes.render(api, "lass", min, max, filter, false, threads, RenderSession.OPTION, session.id());
        } finally {
            session.unregister();
        }
        return session;
    }

    @Test
    void fullPolicyTakesEveryGridPointOnce() {
        RenderSession s = render(TestScenes.spheres(W, H), new RenderSession("full", st -> new FullPolicy()), 0, 2,
            "gaussian", 2);
        SamplerSettings st = s.settings();
        long expected = 0;
        for (int y0 = 0; y0 < H; y0 += st.bucketSize) {
            for (int x0 = 0; x0 < W; x0 += st.bucketSize) {
                int bw = Math.min(st.bucketSize, W - x0);
                int bh = Math.min(st.bucketSize, H - y0);
                expected += (long) gridSide(bw, st) * gridSide(bh, st);
            }
        }
        assertEquals(expected, s.counters().samplesTaken);
        // Every node above the finest level is refined.
        assertEquals(s.counters().totalVisited(), s.counters().totalRefined());
        assertTrue(s.primarySamplesPerPixel() >= 16, "aa 0 2 takes at least 16 samples per pixel");
    }

    private static int gridSide(int pixels, SamplerSettings st) {
        int n = pixels * st.subpixelsPerPixel + 2 * st.filterBorder;
        n = (n + st.maxStep - 1) / st.maxStep * st.maxStep;
        return n + 1;
    }

    @Test
    void oracleRefinesExactlyWhereTheLabelSaysAndIsDeterministic() {
        double threshold = 0.05;
        FullDepthStore store = new FullDepthStore();
        render(TestScenes.spheres(W, H), new RenderSession("full", st -> new FullPolicy()).addObserver(store), 0, 2,
            "gaussian", 2);
        List<String> violations = new ArrayList<>();
        long[] checked = {0};
        BucketObserver checker = (seq, bucket, grid) -> {
            SampleGrid full = store.get(bucket.x0(), bucket.y0());
            SamplerSettings st = bucket.settings();
            for (int x = 0; x < grid.width - 1; x += st.maxStep) {
                for (int y = 0; y < grid.height - 1; y += st.maxStep) {
                    checkNode(grid, full, st, x, y, st.maxStep, threshold, violations, checked);
                }
            }
        };
        TestScenes.Capture[] images = new TestScenes.Capture[2];
        for (int run = 0; run < 2; run++) {
            RenderSession session = new RenderSession("oracle", st -> new OraclePolicy(new org.lass.features.LabelRule(LabelKind.MEAN, threshold, 1.0)));
            if (run == 0) {
                session.addObserver(checker);
            }
            session.register();
            images[run] = TestScenes.render(TestScenes.spheres(W, H), "lass", 0, 2, "gaussian", false, run + 1,
                RenderSession.OPTION, session.id());
            session.unregister();
            assertTrue(session.counters().totalRefined() < session.counters().totalVisited(),
                "the oracle should leave some nodes unrefined");
        }
        assertTrue(checked[0] > 100, "too few nodes checked: " + checked[0]);
        assertEquals(List.of(), violations);
        assertArrayEquals(images[0].rgb, images[1].rgb, "oracle renders differ between runs / thread counts");
    }

    private static void checkNode(SampleGrid grid, SampleGrid full, SamplerSettings st, int x, int y, int step,
                                  double threshold, List<String> violations, long[] checked) {
        if (step <= st.minStep) {
            return;
        }
        int centre = grid.index(x + step / 2, y + step / 2);
        boolean refined = grid.isSampled(centre);
        Node n = new Node().set(full, x, y, step, st.levelOf(step), 0);
        double score = NodeLabel.score(LabelKind.MEAN, n);
        checked[0]++;
        if (refined != (score > threshold)) {
            violations.add(n + " refined=" + refined + " score=" + score);
        }
        if (refined) {
            int h = step / 2;
            checkNode(grid, full, st, x, y, h, threshold, violations, checked);
            checkNode(grid, full, st, x + h, y, h, threshold, violations, checked);
            checkNode(grid, full, st, x, y + h, h, threshold, violations, checked);
            checkNode(grid, full, st, x + h, y + h, h, threshold, violations, checked);
        }
    }

    @Test
    void replayedRendersEqualTracedOnes() {
        SunflowAPI api = TestScenes.spheres(W, H);
        FullDepthStore store = new FullDepthStore();
        render(api, new RenderSession("full", st -> new FullPolicy()).addObserver(store), 0, 2, "gaussian", 2);
        RenderSession traced = new RenderSession("contrast", st -> new ContrastPolicy()).register();
        TestScenes.Capture real = TestScenes.render(api, "lass", 0, 2, "gaussian", false, 2, RenderSession.OPTION,
            traced.id());
        RenderSession replayed = new RenderSession("contrast", st -> new ContrastPolicy()).replayFrom(store).register();
        TestScenes.Capture copy = TestScenes.render(api, "lass", 0, 2, "gaussian", false, 2, RenderSession.OPTION,
            replayed.id());
        assertArrayEquals(real.rgb, copy.rgb);
        assertEquals(traced.counters().samplesTaken, replayed.counters().samplesTaken);
        assertArrayEquals(traced.samplesPerPixel(), replayed.samplesPerPixel());
    }

    @Test
    void trainingStreamDoesNotDependOnThreadCount() {
        List<List<String>> streams = new ArrayList<>();
        for (int threads = 1; threads <= 2; threads++) {
            List<String> lines = new ArrayList<>();
            TrainingObserver obs = new TrainingObserver(FeatureSchema.of(FeatureSet.EXTENDED), new org.lass.features.LabelRule(LabelKind.MEAN, 0.05, 1.0),
                (f, score, r) -> lines.add(java.util.Arrays.toString(f) + score + r));
            render(TestScenes.spheres(W, H), new RenderSession("full", st -> new FullPolicy()).addObserver(obs), 0, 2,
                "gaussian", threads);
            assertEquals(0, obs.pendingBuckets());
            assertEquals(lines.size(), obs.instances());
            assertTrue(obs.positives() > 0 && obs.positives() < obs.instances(), "both classes present");
            streams.add(lines);
        }
        assertEquals(streams.get(0), streams.get(1));
    }
}
