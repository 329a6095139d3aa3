package org.lass.sampling;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.lass.grid.Node;
import org.lass.grid.SampleGrid;
import org.lass.learning.TrainingObserver;
import org.lass.model.RefineClassifier;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.Renderer;
import org.lass.scene.SceneLoader;
import org.lass.testkit.ProjectDir;
import org.lass.testkit.SessionRender;

/**
 * The context order (coarse grid first, a refined node's five new points before its children)
 * changes no sample value, and leaves the full and contrast policies byte-identical to Sunflow's
 * own sampler on every shipped and hard scene, before and after a context-ordered render in the
 * same JVM. The features a context policy reads while rendering are those the training pass
 * computes for the same nodes.
 */
@Timeout(value = 120, unit = TimeUnit.SECONDS)
class ContextOrderTest {
    private static final Path PROJECT = ProjectDir.path();
    private static final int W = 40;
    private static final int H = 24;

    /** Refines every node, in the context order. */
    static final class ContextFull implements RefinePolicy {
        @Override
        public String name() {
            return "full";
        }

        @Override
        public boolean wantsContext() {
            return true;
        }

        @Override
        public boolean refine(Node node) {
            return true;
        }
    }

    static Stream<Path> scenes() throws IOException {
        List<Path> all = new ArrayList<>();
        for (Path folder : List.of(PROJECT.resolve("scenes"), PROJECT.resolve("scenes/hard"))) {
            try (Stream<Path> files = Files.list(folder)) {
                files.filter(p -> p.toString().endsWith(".sc") || p.toString().endsWith(".java"))
                    .filter(p -> !p.getFileName().toString().endsWith("_part.sc"))
                    .sorted().forEach(all::add);
            }
        }
        return all.stream();
    }

    private static int threads = 2;

    private static RenderOptions small() {
        return new RenderOptions().resolution(W, H).antiAliasing(0, 2).threads(threads);
    }

    private static CapturingDisplay lass(LoadedScene scene, RenderSession session) {
        return SessionRender.render(scene, session, small());
    }

    private static CapturingDisplay stock(LoadedScene scene) {
        scene.apply(small().sampler("bucket"));
        CapturingDisplay d = new CapturingDisplay();
        Renderer.render(scene, d);
        return d;
    }

    /** The 8-bit pixels as Sunflow's PNG writer would store them. */
    private static int[] bytes(CapturingDisplay d) {
        java.awt.image.BufferedImage image = d.toWrittenImage().toDisplayImage();
        return image.getRGB(0, 0, d.width(), d.height(), null, 0, d.width());
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("scenes")
    void contextOrderChangesNoSampleAndFullAndContrastStayStock(Path file) {
        LoadedScene scene = SceneLoader.load(file);
        // An order-dependent cache repeats only when buckets come in one order: one thread.
        threads = scene.usesOrderDependentCache() ? 1 : 2;
        int[] stockContrast = bytes(stock(scene));
        int[] before = bytes(lass(scene, new RenderSession("contrast", s -> new ContrastPolicy())));
        assertArrayEquals(stockContrast, before, "contrast equals stock before any context-ordered render");

        FullDepthStore sunflowOrder = new FullDepthStore();
        CapturingDisplay full = lass(scene, new RenderSession("full", s -> new FullPolicy()).addObserver(sunflowOrder));
        FullDepthStore contextOrder = new FullDepthStore();
        CapturingDisplay contextFull = lass(scene, new RenderSession("full", s -> new ContextFull())
            .addObserver(contextOrder));
        if (!scene.usesOrderDependentCache()) {
            assertEquals(sunflowOrder.buckets(), contextOrder.buckets());
            for (int by = 0; by < H; by += 32) {
                for (int bx = 0; bx < W; bx += 32) {
                    assertSameSamples(sunflowOrder.get(bx, by), contextOrder.get(bx, by), file + " bucket " + bx + "," + by);
                }
            }
            assertArrayEquals(bytes(full), bytes(contextFull), "context order gives the full render's image");
        }

        assertArrayEquals(stockContrast, bytes(lass(scene, new RenderSession("contrast", s -> new ContrastPolicy()))),
            "contrast equals stock after a context-ordered render in the same JVM");
        if (!scene.usesOrderDependentCache()) {
            // (aa 2 2 traces in another order than a refinement at aa 0 2, so a cache would differ)
            scene.apply(small().sampler("bucket").antiAliasing(2, 2));
            CapturingDisplay stockFull = new CapturingDisplay();
            Renderer.render(scene, stockFull);
            assertArrayEquals(bytes(stockFull), bytes(full), "full equals stock aa 2 2");
        }
    }

    private static void assertSameSamples(SampleGrid a, SampleGrid b, String where) {
        assertTrue(a != null && b != null, where + ": recorded in both orders");
        assertEquals(a.size(), b.size(), where);
        for (int i = 0; i < a.size(); i++) {
            String at = where + ", grid point " + i;
            assertEquals(Float.floatToIntBits(a.red[i]), Float.floatToIntBits(b.red[i]), at);
            assertEquals(Float.floatToIntBits(a.green[i]), Float.floatToIntBits(b.green[i]), at);
            assertEquals(Float.floatToIntBits(a.blue[i]), Float.floatToIntBits(b.blue[i]), at);
            assertEquals(Float.floatToIntBits(a.alpha[i]), Float.floatToIntBits(b.alpha[i]), at);
            assertEquals(Float.floatToIntBits(a.normalX[i]), Float.floatToIntBits(b.normalX[i]), at);
        }
        // Sunflow may build new instance objects per render: compare which points share an object.
        assertSamePartition(a.instance, b.instance, where + ": instances");
        assertSamePartition(a.shader, b.shader, where + ": shaders");
    }

    private static void assertSamePartition(Object[] a, Object[] b, String where) {
        java.util.Map<Object, Object> forward = new java.util.IdentityHashMap<>();
        java.util.Map<Object, Object> backward = new java.util.IdentityHashMap<>();
        for (int i = 0; i < a.length; i++) {
            assertEquals(a[i] == null, b[i] == null, where + " at grid point " + i);
            if (a[i] != null) {
                Object fa = forward.putIfAbsent(a[i], b[i]);
                Object fb = backward.putIfAbsent(b[i], a[i]);
                assertTrue((fa == null || fa == b[i]) && (fb == null || fb == a[i]), where + " differ at grid point " + i);
            }
        }
    }

    /**
     * Every feature vector a context policy queries while rendering (decisions take only what the
     * context order has traced) is one the training pass wrote for the same bucket's full grid.
     */
    @Test
    void renderTimeFeaturesEqualTrainingFeatures() {
        threads = 2;
        LoadedScene scene = SceneLoader.load(PROJECT.resolve("scenes/gumbo_teapot.sc"));
        FeatureSchema schema = FeatureSchema.of(FeatureSet.CONTEXT);
        Set<String> trained = new HashSet<>();
        TrainingObserver observer = new TrainingObserver(schema, new LabelRule(LabelKind.MEAN, 0.05, 2),
            (features, score, refine) -> trained.add(java.util.Arrays.toString(features)));
        FullDepthStore store = new FullDepthStore();
        lass(scene, new RenderSession("full", s -> new FullPolicy()).addObserver(observer).addObserver(store));
        assertTrue(trained.size() > 1000, "training instances: " + trained.size());

        Set<String> queried = java.util.Collections.synchronizedSet(new HashSet<>());
        long[] decisions = {0};
        // Refines where a context feature is large, so that levels above and below are queried.
        RefineClassifier recorder = new RefineClassifier() {
            @Override
            public double probabilityOfRefine(double[] f) {
                queried.add(java.util.Arrays.toString(f));
                synchronized (decisions) {
                    decisions[0]++;
                }
                return f[org.lass.features.FeatureExtractor.CONTEXT_START + 3] > 0.05 && f[17] > 0.05 ? 1 : 0;
            }

            @Override
            public RefineClassifier copyForThread() {
                return this;
            }

            @Override
            public int featureCount() {
                return schema.size();
            }

            @Override
            public String describe() {
                return "recorder";
            }
        };
        for (boolean replay : new boolean[] {false, true}) {
            queried.clear();
            RenderSession session = new RenderSession("learned", LearnedPolicy.factory(schema, recorder, 0.5));
            if (replay) {
                session.replayFrom(store);
            }
            lass(scene, session);
            assertTrue(session.counters().totalRefined() > 0 && session.counters().totalRefined()
                < session.counters().totalVisited(), "some nodes refined, not all: " + session.counters().totalRefined()
                + " of " + session.counters().totalVisited());
            Set<String> missing = new HashSet<>(queried);
            missing.removeAll(trained);
            assertTrue(missing.isEmpty(), (replay ? "replayed" : "traced") + " render queried " + missing.size() + " of "
                + queried.size() + " feature vectors the training pass never wrote, e.g. "
                + missing.stream().findFirst().orElse(""));
        }
    }
}
