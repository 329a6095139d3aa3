package org.lass.sampling;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.lass.grid.Node;
import org.lass.grid.SampleGrid;
import org.sunflow.SunflowAPI;

/**
 * With several rays per point ({@code aa.samples > 1}) Sunflow adds a retraced point's hits to
 * the coverage it had by interpolation; lass does so only with {@link SamplerSettings#sunflowCoverage}
 * (the contrast policy's Sunflow bytes). The oracle and replay copy such a point instead of tracing
 * it ({@code GridTracer.copyTraced}); with the quirk and without, their pixels, coverage included,
 * must equal a render that traces with the same decisions.
 */
class RetracedAlphaTest {
    private static final int W = 40;
    private static final int H = 30;

    @BeforeAll
    static void registerSampler() {
        LassSampler.register();
    }

    /** Records the decisions of a policy in the order the refiner asks (one thread: a fixed order). */
    private static final class Recording implements RefinePolicy {
        private final RefinePolicy inner;
        private final List<Boolean> decisions;

        Recording(RefinePolicy inner, List<Boolean> decisions) {
            this.inner = inner;
            this.decisions = decisions;
        }

        @Override
        public String name() {
            return inner.name();
        }

        @Override
        public boolean needsFullDepth() {
            return inner.needsFullDepth();
        }

        @Override
        public void beginBucket(SampleGrid fullDepth) {
            inner.beginBucket(fullDepth);
        }

        @Override
        public boolean refine(Node node) {
            boolean r = inner.refine(node);
            decisions.add(r);
            return r;
        }
    }

    /** Plays recorded decisions back, tracing every sample. */
    private static final class Playback implements RefinePolicy {
        private final List<Boolean> decisions;
        private int next;

        Playback(List<Boolean> decisions) {
            this.decisions = decisions;
        }

        @Override
        public String name() {
            return "playback";
        }

        @Override
        public boolean refine(Node node) {
            return decisions.get(next++);
        }
    }

    private static boolean sunflowCoverage;

    private static TestScenes.Capture render(SunflowAPI api, RenderSession session) {
        if (sunflowCoverage) {
            session.withSunflowCoverage();
        }
        session.register();
        try {
            api.parameter("aa.samples", 3);
            return TestScenes.render(api, "lass", 0, 2, "gaussian", false, 1, RenderSession.OPTION, session.id());
        } finally {
            session.unregister();
        }
    }

    private static int[] rgba(TestScenes.Capture c) {
        int[] p = new int[c.width * c.height];
        for (int i = 0; i < p.length; i++) {
            p[i] = c.rgba8(i);
        }
        return p;
    }

    @ParameterizedTest(name = "Sunflow''s coverage {0}")
    @ValueSource(booleans = {true, false})
    void oracleAndReplayEqualATracedRenderWithTheirDecisions(boolean sunflowCoverage) {
        RetracedAlphaTest.sunflowCoverage = sunflowCoverage;
        SunflowAPI api = TestScenes.spheres(W, H);
        List<Boolean> decisions = new ArrayList<>();
        LabelRule rule = new LabelRule(LabelKind.MEAN, 0.05, 1.0);
        RenderSession oracleSession = new RenderSession("oracle", s -> new Recording(new OraclePolicy(rule), decisions));
        TestScenes.Capture oracle = render(api, oracleSession);
        long refined = decisions.stream().filter(d -> d).count();
        assertTrue(refined > 0 && refined < decisions.size(), "a mixed render: " + refined + " of " + decisions.size());

        RenderSession tracedSession = new RenderSession("playback", s -> new Playback(decisions));
        TestScenes.Capture traced = render(api, tracedSession);
        assertEquals(tracedSession.counters().samplesTaken, oracleSession.counters().samplesTaken);
        int[] tracedPixels = rgba(traced);
        boolean partialCoverage = false;
        for (float a : traced.alpha) {
            partialCoverage |= a > 0 && a < 1;
        }
        assertTrue(partialCoverage, "the scene has edges against the background");
        assertArrayEquals(tracedPixels, rgba(oracle), "oracle against traced");
        assertArrayEquals(traced.alpha, oracle.alpha, "oracle coverage against traced");

        FullDepthStore store = new FullDepthStore();
        render(api, new RenderSession("full", s -> new FullPolicy()).addObserver(store));
        TestScenes.Capture replayed = render(api, new RenderSession("playback", s -> new Playback(decisions))
            .replayFrom(store));
        assertArrayEquals(tracedPixels, rgba(replayed), "replay against traced");
        assertArrayEquals(traced.alpha, replayed.alpha, "replayed coverage against traced");
    }
}
