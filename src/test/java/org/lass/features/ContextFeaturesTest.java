package org.lass.features;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.lass.grid.Node;
import org.lass.grid.SampleGrid;

/**
 * Each context feature on hand-built grids, against its definition computed here from the grid's
 * display colours (not values copied from output).
 */
class ContextFeaturesTest {
    private static final int TOP = 4;
    /** Coarse points per side; the grid has (COARSE - 1) * TOP + 1 points per side. */
    private static final int COARSE = 7;
    private static final int SIDE = (COARSE - 1) * TOP + 1;
    private static final int BASE = FeatureExtractor.CONTEXT_START;

    private static SampleGrid randomGrid(long seed) {
        SampleGrid g = new SampleGrid(SIDE, SIDE, 0, 0);
        Random random = new Random(seed);
        for (int i = 0; i < g.size(); i++) {
            g.red[i] = random.nextFloat();
            g.green[i] = random.nextFloat() * 0.5f;
            g.blue[i] = random.nextFloat() * 2f;
            g.alpha[i] = 1f;
            g.state[i] = SampleGrid.SAMPLED;
            g.encodeDisplay(i);
        }
        return g;
    }

    private static double[] extract(SampleGrid g, int x, int y, int step) {
        FeatureSchema schema = FeatureSchema.of(FeatureSet.CONTEXT);
        double[] out = new double[schema.size()];
        int level = Integer.numberOfTrailingZeros(TOP) - Integer.numberOfTrailingZeros(step);
        new FeatureExtractor(schema).extract(new Node().set(g, x, y, step, level, 0.1f).topStep(TOP), out);
        return out;
    }

    private static double dist(SampleGrid g, int a, int b) {
        return Math.abs(g.displayRed[a] - g.displayRed[b]) + Math.abs(g.displayGreen[a] - g.displayGreen[b])
            + Math.abs(g.displayBlue[a] - g.displayBlue[b]);
    }

    private static int coarse(SampleGrid g, int cx, int cy) {
        int x = Math.max(0, Math.min(COARSE - 1, cx));
        int y = Math.max(0, Math.min(COARSE - 1, cy));
        return g.index(x * TOP, y * TOP);
    }

    /** Distance of a coarse point (window coordinates clamped first) from the mean of its four clamped axis neighbours. */
    private static double dev(SampleGrid g, int wx, int wy) {
        int cx = Math.max(0, Math.min(COARSE - 1, wx));
        int cy = Math.max(0, Math.min(COARSE - 1, wy));
        int p = coarse(g, cx, cy);
        int[] n = {coarse(g, cx - 1, cy), coarse(g, cx + 1, cy), coarse(g, cx, cy - 1), coarse(g, cx, cy + 1)};
        double r = g.displayRed[p];
        double gr = g.displayGreen[p];
        double b = g.displayBlue[p];
        for (int q : n) {
            r -= g.displayRed[q] / 4;
            gr -= g.displayGreen[q] / 4;
            b -= g.displayBlue[q] / 4;
        }
        return Math.abs(r) + Math.abs(gr) + Math.abs(b);
    }

    @Test
    void coarseWindowFeaturesFollowTheirDefinitions() {
        SampleGrid g = randomGrid(7);
        // Interior top-level nodes and nodes at the grid's edges (clamped windows).
        int[][] nodes = {{2, 3}, {0, 0}, {5, 5}, {0, 4}, {3, 0}};
        for (int[] n : nodes) {
            int cx = n[0];
            int cy = n[1];
            double[] f = extract(g, cx * TOP, cy * TOP, TOP);
            double cornerDev = 0;
            double ringMax = 0;
            double devSum = 0;
            double[] sum = new double[3];
            double[] sq = new double[3];
            for (int dy = -1; dy <= 2; dy++) {
                for (int dx = -1; dx <= 2; dx++) {
                    int p = coarse(g, cx + dx, cy + dy);
                    devSum += dev(g, cx + dx, cy + dy);
                    double[] c = {g.displayRed[p], g.displayGreen[p], g.displayBlue[p]};
                    for (int k = 0; k < 3; k++) {
                        sum[k] += c[k];
                        sq[k] += c[k] * c[k];
                    }
                    boolean corner = dx >= 0 && dx <= 1 && dy >= 0 && dy <= 1;
                    if (corner) {
                        cornerDev = Math.max(cornerDev, dev(g, cx + dx, cy + dy));
                    } else {
                        int nearest = coarse(g, cx + Math.max(0, Math.min(1, dx)), cy + Math.max(0, Math.min(1, dy)));
                        ringMax = Math.max(ringMax, dist(g, p, nearest));
                    }
                }
            }
            double variance = 0;
            for (int k = 0; k < 3; k++) {
                variance += sq[k] / 16 - (sum[k] / 16) * (sum[k] / 16);
            }
            String at = "node at coarse " + cx + "," + cy;
            assertEquals(cornerDev, f[BASE], 1e-5, at + ": ctx_corner_dev");
            assertEquals(ringMax, f[BASE + 1], 1e-5, at + ": ctx_ring_max_diff");
            assertEquals(0, f[BASE + 2], at + ": no instance or shader anywhere, no change");
            assertEquals(devSum / 16, f[BASE + 3], 1e-5, at + ": ctx_noise");
            assertEquals(variance, f[BASE + 4], 1e-5, at + ": ctx_window_var");
            assertEquals(0, f[BASE + 5], at + ": no parent at the top level");
            assertEquals(0, f[BASE + 6], at);
            assertEquals(0.25, f[BASE + 7], at);
            assertEquals(-1, f[BASE + 8], at);
        }
    }

    @Test
    void aFlatOrLinearNeighbourhoodHasNoDeviation() {
        SampleGrid g = new SampleGrid(SIDE, SIDE, 0, 0);
        for (int y = 0; y < SIDE; y++) {
            for (int x = 0; x < SIDE; x++) {
                int i = g.index(x, y);
                // Linear in x in display space (the encoding is applied to the sample).
                g.red[i] = g.green[i] = g.blue[i] = 0.25f;
                g.state[i] = SampleGrid.SAMPLED;
                g.encodeDisplay(i);
                g.displayRed[i] = 0.1f + 0.02f * x;
            }
        }
        double[] f = extract(g, 2 * TOP, 2 * TOP, TOP);
        assertEquals(0, f[BASE], 1e-6, "linear ramp: corners lie on the mean of their neighbours");
        assertEquals(0, f[BASE + 3], 1e-6);
        assertEquals(0.02 * TOP, f[BASE + 1], 1e-6, "ring's largest difference is one coarse step of the ramp");
    }

    @Test
    void aRingPointOnAnotherObjectIsAChange() {
        SampleGrid g = randomGrid(3);
        org.sunflow.core.Instance other = new org.sunflow.core.Instance();
        int cx = 2;
        int cy = 2;
        g.instance[coarse(g, cx - 1, cy + 2)] = other;
        assertEquals(1, extract(g, cx * TOP, cy * TOP, TOP)[BASE + 2]);
        // A point outside the 4x4 window is not seen.
        SampleGrid h = randomGrid(3);
        h.instance[coarse(h, cx + 3, cy)] = other;
        assertEquals(0, extract(h, cx * TOP, cy * TOP, TOP)[BASE + 2]);
    }

    @Test
    void parentFeaturesComeFromTheParentsNinePoints() {
        SampleGrid g = randomGrid(11);
        int px = 2 * TOP;
        int py = 3 * TOP;
        int s = TOP / 2;
        for (int child = 0; child < 4; child++) {
            int x = px + (child & 1) * s;
            int y = py + (child >> 1) * s;
            double[] f = extract(g, x, y, s);
            int[][] p = new int[3][3];
            for (int j = 0; j < 3; j++) {
                for (int i = 0; i < 3; i++) {
                    p[i][j] = g.index(px + i * s, py + j * s);
                }
            }
            double[] gains = {
                gain(g, p[1][0], p[0][0], p[2][0]), gain(g, p[0][1], p[0][0], p[0][2]),
                gain(g, p[2][1], p[2][0], p[2][2]), gain(g, p[1][2], p[0][2], p[2][2]),
                centreGain(g, p[1][1], p[0][0], p[2][0], p[0][2], p[2][2]),
            };
            double mean = 0;
            double max = 0;
            for (double v : gains) {
                mean += v / 5;
                max = Math.max(max, v);
            }
            double[] spreads = new double[4];
            for (int c = 0; c < 4; c++) {
                int i0 = c & 1;
                int j0 = c >> 1;
                int[] corners = {p[i0][j0], p[i0 + 1][j0], p[i0][j0 + 1], p[i0 + 1][j0 + 1]};
                for (int a = 0; a < 4; a++) {
                    for (int b = a + 1; b < 4; b++) {
                        spreads[c] = Math.max(spreads[c], dist(g, corners[a], corners[b]));
                    }
                }
            }
            double total = spreads[0] + spreads[1] + spreads[2] + spreads[3];
            String at = "child " + child;
            assertEquals(mean, f[BASE + 5], 1e-5, at + ": parent_gain_mean");
            assertEquals(max, f[BASE + 6], 1e-5, at + ": parent_gain_max");
            assertEquals(spreads[child] / total, f[BASE + 7], 1e-5, at + ": sibling_share");
            assertEquals(child, f[BASE + 8], at + ": child_index");
            // The coarse features are the top-level ancestor's.
            double[] top = extract(g, px, py, TOP);
            for (int k = 0; k < 5; k++) {
                assertEquals(top[BASE + k], f[BASE + k], at + ": coarse feature " + k + " inherited");
            }
        }
    }

    private static double gain(SampleGrid g, int m, int a, int b) {
        return Math.abs(g.displayRed[m] - (g.displayRed[a] + g.displayRed[b]) / 2)
            + Math.abs(g.displayGreen[m] - (g.displayGreen[a] + g.displayGreen[b]) / 2)
            + Math.abs(g.displayBlue[m] - (g.displayBlue[a] + g.displayBlue[b]) / 2);
    }

    private static double centreGain(SampleGrid g, int m, int a, int b, int c, int d) {
        return Math.abs(g.displayRed[m] - (g.displayRed[a] + g.displayRed[b] + g.displayRed[c] + g.displayRed[d]) / 4)
            + Math.abs(g.displayGreen[m] - (g.displayGreen[a] + g.displayGreen[b] + g.displayGreen[c]
                + g.displayGreen[d]) / 4)
            + Math.abs(g.displayBlue[m] - (g.displayBlue[a] + g.displayBlue[b] + g.displayBlue[c]
                + g.displayBlue[d]) / 4);
    }

    @Test
    void contextFeaturesRefuseANodeWithoutTheCoarseSpacing() {
        SampleGrid g = randomGrid(1);
        FeatureSchema schema = FeatureSchema.of(FeatureSet.CONTEXT);
        Node node = new Node().set(g, 0, 0, TOP, 0, 0.1f);
        assertThrows(IllegalStateException.class, () -> new FeatureExtractor(schema).extract(node, new double[schema.size()]));
    }

    @Test
    void labelRuleScalesTheThresholdPerLevel() {
        LabelRule paper = new LabelRule(LabelKind.MEAN, 0.05, 1);
        LabelRule doubling = new LabelRule(LabelKind.MEAN, 0.05, 2);
        assertEquals(0.05, paper.thresholdAt(3));
        assertEquals(0.2, doubling.thresholdAt(2), 1e-15);
        assertEquals(0.025, doubling.thresholdAt(-1), 1e-15);
        assertEquals(true, doubling.refine(0.11, 1));
        assertEquals(false, doubling.refine(0.09, 1));
        assertEquals(true, paper.refine(0.09, 1));
        assertThrows(IllegalArgumentException.class, () -> new LabelRule(LabelKind.MEAN, 0.05, 0));
        assertThrows(IllegalArgumentException.class, () -> new LabelRule(LabelKind.MEAN, -1, 2));
        assertThrows(IllegalArgumentException.class, () -> new LabelRule(LabelKind.MEAN, 0.1, Double.NaN));
    }
}
