package org.lass.gui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.features.FeatureExtractor;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.lass.features.NodeLabel;
import org.lass.grid.Node;
import org.lass.grid.SampleGrid;
import org.lass.sampling.BucketGeometry;
import org.lass.sampling.Policies;
import org.lass.sampling.RenderSession;
import org.lass.sampling.SamplerSettings;
import org.lass.scene.RenderOptions;
import org.lass.scene.SceneLoader;
import org.lass.testkit.SessionRender;

/**
 * The inspector's nodes against the same nodes taken independently: the test renders the whole
 * image itself (its own session, every bucket's final grid kept by an observer), once with the
 * contrast policy and once at full depth, and computes each node's corners, features, decision
 * (a refined node's centre is sampled) and oracle label from those grids with the feature
 * extractor and the label code directly.
 */
class PixelInspectorTest {
    private static final int W = 64;
    private static final int H = 48;

    @TempDir
    static Path folder;
    static Path scene;
    static PreviewModel model;
    static PreviewRenderer renderer;
    static Grids contrast;
    static Grids full;

    /** Each bucket's final grid of one whole render, keyed by bucket corner. */
    record Grids(Map<Long, SampleGrid> grids, Map<Long, BucketGeometry> geometry, SamplerSettings settings,
            int[] samples) {
        SampleGrid at(int x, int y) {
            return grids.get(key(x - x % settings.bucketSize, y - y % settings.bucketSize));
        }

        BucketGeometry geometryAt(int x, int y) {
            return geometry.get(key(x - x % settings.bucketSize, y - y % settings.bucketSize));
        }
    }

    private static long key(int x, int y) {
        return ((long) x << 32) | y;
    }

    private static Grids renderKeepingGrids(String policy) {
        Map<Long, SampleGrid> grids = new HashMap<>();
        Map<Long, BucketGeometry> geometry = new HashMap<>();
        RenderSession session = new RenderSession(policy, Policies.factory(policy,
                new LabelRule(LabelKind.MEAN, 0.1, LabelRule.DEFAULT_LEVEL_SCALE))).addObserver((seq, g, grid) -> {
                    synchronized (grids) {
                        grids.put(key(g.x0(), g.y0()), grid);
                        geometry.put(key(g.x0(), g.y0()), g);
                    }
                });
        SessionRender.render(SceneLoader.load(scene), session, new RenderOptions().threads(2));
        return new Grids(grids, geometry, session.settings(), session.samplesPerPixel());
    }

    @BeforeAll
    static void render() throws Exception {
        scene = GuiTestScenes.spheres(folder, W, H, 0, 2);
        model = new PreviewModel();
        renderer = new PreviewRenderer(model);
        renderer.start(new PreviewRequest(scene, PreviewChoice.named("contrast"), null, null, 2));
        assertTrue(renderer.awaitIdle(60_000));
        assertEquals(PreviewModel.RenderState.DONE, model.state(), model.statusText());
        contrast = renderKeepingGrids("contrast");
        full = renderKeepingGrids("full");
    }

    private static PixelInspector.PixelReport inspect(int x, int y) {
        PixelInspector.Source source = renderer.inspectable(model);
        assertNotNull(source, "a finished lass render can be inspected");
        return PixelInspector.inspect(source, x, y);
    }

    @Test
    void nodesAreTheRendersNodesWithTheirFeaturesDecisionsAndOracleLabels() {
        FeatureSchema schema = FeatureSchema.of(FeatureSet.EXTENDED);
        FeatureExtractor extractor = new FeatureExtractor(schema);
        LabelRule rule = new LabelRule(LabelKind.MEAN, 0.1, LabelRule.DEFAULT_LEVEL_SCALE);
        int refinedSeen = 0;
        int keptSeen = 0;
        // Pixels on a sphere's edge, on a flat floor and in the sky, in several buckets.
        int[][] pixels = {{21, 20}, {40, 25}, {5, 40}, {33, 33}, {60, 2}, {17, 27}};
        for (int[] p : pixels) {
            PixelInspector.PixelReport report = inspect(p[0], p[1]);
            assertEquals(p[0] / 32, report.bucketX());
            assertEquals(model.progress().samplesAt(p[0], p[1]), report.replayedSamples(), "the replay is the render's bucket");
            assertEquals(contrast.samples()[p[0] + p[1] * W], report.replayedSamples());
            assertFalse(report.nodes().isEmpty(), "aa 0 2 decides levels 0 and 1");
            SampleGrid grid = contrast.at(p[0], p[1]);
            SampleGrid fullGrid = full.at(p[0], p[1]);
            SamplerSettings s = contrast.settings();
            BucketGeometry g = contrast.geometryAt(p[0], p[1]);
            int gx = g.gridXOfPixel(p[0] - g.x0());
            int gy = g.gridYOfPixel(p[1] - g.y0());
            for (PixelInspector.NodeReport n : report.nodes()) {
                assertTrue(n.gridX() < gx + s.subpixelsPerPixel && n.gridX() + n.step() > gx, "node covers the pixel");
                assertEquals(s.levelOf(n.step()), n.level());
                Node node = new Node().set(grid, n.gridX(), n.gridY(), n.step(), n.level(), 0f).topStep(s.maxStep);
                double[] expected = new double[schema.size()];
                extractor.extract(node, expected);
                assertArrayEquals(expected, n.features(), "features of " + n);
                for (int c = 0; c < 4; c++) {
                    int corner = c == 0 ? node.corner00() : c == 1 ? node.corner01() : c == 2 ? node.corner10()
                            : node.corner11();
                    assertEquals(grid.displayRed[corner], n.corners()[3 * c], 0.0);
                    assertEquals(grid.displayGreen[corner], n.corners()[3 * c + 1], 0.0);
                    assertEquals(grid.displayBlue[corner], n.corners()[3 * c + 2], 0.0);
                }
                // A refined node took its centre; an unrefined one left it filled.
                int half = n.step() / 2;
                boolean centreSampled = grid.isSampled(grid.index(n.gridX() + half, n.gridY() + half));
                assertEquals(centreSampled, n.refined(), "decision of " + n);
                Node fullNode = new Node().set(fullGrid, n.gridX(), n.gridY(), n.step(), n.level(), 0f);
                assertEquals(NodeLabel.score(LabelKind.MEAN, fullNode), n.oracleScore(), 1e-12);
                assertEquals(rule.refine(fullNode), n.oracleRefine());
                assertNull(n.modelOutput(), "no model behind the contrast policy");
                if (n.refined()) {
                    refinedSeen++;
                } else {
                    keptSeen++;
                }
            }
            assertTrue(report.text(model.progress().samplesAt(p[0], p[1])).contains("level 0 node"));
        }
        assertTrue(refinedSeen > 0 && keptSeen > 0, "refined " + refinedSeen + ", kept " + keptSeen);
    }

    @Test
    void pixelsOutsideTheImageAreRefused() {
        assertThrows(IllegalArgumentException.class, () -> inspect(W, 0));
        assertThrows(IllegalArgumentException.class, () -> inspect(0, -1));
    }
}
