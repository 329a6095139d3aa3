package org.lass.features;

import org.lass.grid.Node;
import org.lass.grid.SampleGrid;

/**
 * The context features of a node: what a context-ordered refiner has already traced when it
 * decides. Two sources, both free (their samples are taken anyway):
 * <ul>
 * <li>the bucket's <em>coarse grid</em> (points at the top-level spacing {@code S}), traced before
 * any decision. Around the node's top-level ancestor (corner {@code (tx, ty)}): the 4x4 window of
 * coarse points {@code (tx + dx S, ty + dy S)}, {@code dx, dy in -1..2} (the ancestor's corners and
 * the ring of 12 around them), and the 6x6 window ({@code -2..3}) for a noise estimate. Window
 * coordinates are clamped to the grid.</li>
 * <li>below the top level, the <em>parent's 3x3 points</em>: a refined node takes its five new
 * points before deciding any child.</li>
 * </ul>
 * Every feature reads only those points, so it is the same function of the samples in a
 * full-depth training grid and during an adaptive render.
 *
 * <p>Colour distances are summed absolute display-colour differences over R, G, B. The corner
 * deviation {@code dev(p)} of a coarse point is its distance to the mean of its four axis
 * neighbours at spacing S: a local detail and noise estimate (a flat or linear neighbourhood gives
 * 0). Features, in order:
 * <ol>
 * <li>{@code ctx_corner_dev}: the largest {@code dev} of the ancestor's four corners;</li>
 * <li>{@code ctx_ring_max_diff}: the largest distance from a ring point to its nearest corner;</li>
 * <li>{@code ctx_ring_change}: 1 when a ring point's instance or shader differs from its nearest
 * corner's;</li>
 * <li>{@code ctx_noise}: the mean {@code dev} over the 4x4 window;</li>
 * <li>{@code ctx_window_var}: the variance of the 4x4 window's colours, summed over channels;</li>
 * <li>{@code parent_gain_mean}, {@code parent_gain_max}: the distances of the parent's five new
 * points (edge midpoints and centre) from the parent's bilinear fill (0 at the top level);</li>
 * <li>{@code sibling_share}: this node's corner spread (largest distance between two corners)
 * over the sum of the four siblings' (0.25 when all are 0, and at the top level);</li>
 * <li>{@code child_index}: which child this is (x + 2y in the parent; -1 at the top level).</li>
 * </ol>
 * Holds per-bucket caches (one instance per thread, like the extractor).
 */
public final class ContextFeatures {
    /** Number of features written by {@link #extract}. */
    public static final int COUNT = 9;

    private SampleGrid devGrid;
    private int devStep;
    private int coarseWidth;
    private int coarseHeight;
    private float[] dev = new float[0];

    private SampleGrid windowGrid;
    private int windowX = -1;
    private int windowY = -1;
    private final double[] window = new double[5];

    /** Writes the {@value #COUNT} context features of {@code node} into {@code out[at ..]}. */
    public void extract(Node node, double[] out, int at) {
        SampleGrid g = node.grid;
        int top = node.topStep;
        if (top <= 0 || node.step > top || top % node.step != 0) {
            throw new IllegalStateException("context features need the coarse grid spacing of the render (node "
                + node + ", top step " + top + ")");
        }
        int tx = node.x - node.x % top;
        int ty = node.y - node.y % top;
        if (g != windowGrid || tx != windowX || ty != windowY) {
            coarseWindow(g, top, tx / top, ty / top);
            windowGrid = g;
            windowX = tx;
            windowY = ty;
        }
        System.arraycopy(window, 0, out, at, 5);
        if (node.step == top) {
            out[at + 5] = 0;
            out[at + 6] = 0;
            out[at + 7] = 0.25;
            out[at + 8] = -1;
        } else {
            parent(node, out, at + 5);
        }
    }

    /** Features 1-5 from the coarse grid around top-level node (cx, cy), in coarse units. */
    private void coarseWindow(SampleGrid g, int top, int cx, int cy) {
        if (g != devGrid || top != devStep) {
            deviations(g, top);
        }
        float cornerDev = 0f;
        for (int j = 0; j <= 1; j++) {
            for (int i = 0; i <= 1; i++) {
                cornerDev = Math.max(cornerDev, dev[coarse(cx + i, cy + j)]);
            }
        }
        float ringMax = 0f;
        boolean change = false;
        double devSum = 0;
        double sumR = 0;
        double sumG = 0;
        double sumB = 0;
        double sqR = 0;
        double sqG = 0;
        double sqB = 0;
        for (int dy = -1; dy <= 2; dy++) {
            for (int dx = -1; dx <= 2; dx++) {
                int c = coarse(cx + dx, cy + dy);
                devSum += dev[c];
                int p = gridIndex(g, top, c);
                double r = g.displayRed[p];
                double gr = g.displayGreen[p];
                double b = g.displayBlue[p];
                sumR += r;
                sumG += gr;
                sumB += b;
                sqR += r * r;
                sqG += gr * gr;
                sqB += b * b;
                boolean ring = dx < 0 || dx > 1 || dy < 0 || dy > 1;
                if (ring) {
                    int nearest = gridIndex(g, top, coarse(cx + Math.max(0, Math.min(1, dx)),
                        cy + Math.max(0, Math.min(1, dy))));
                    ringMax = Math.max(ringMax, g.displayDistance(p, nearest));
                    change |= g.instance[p] != g.instance[nearest] || g.shader[p] != g.shader[nearest];
                }
            }
        }
        double n = 16;
        double variance = (sqR - sumR * sumR / n) / n + (sqG - sumG * sumG / n) / n + (sqB - sumB * sumB / n) / n;
        window[0] = cornerDev;
        window[1] = ringMax;
        window[2] = change ? 1 : 0;
        window[3] = devSum / n;
        window[4] = Math.max(0, variance);
    }

    /** dev of every coarse point of the grid, once per bucket grid. */
    private void deviations(SampleGrid g, int top) {
        coarseWidth = (g.width - 1) / top + 1;
        coarseHeight = (g.height - 1) / top + 1;
        int n = coarseWidth * coarseHeight;
        if (dev.length < n) {
            dev = new float[n];
        }
        for (int cy = 0; cy < coarseHeight; cy++) {
            for (int cx = 0; cx < coarseWidth; cx++) {
                int p = g.index(cx * top, cy * top);
                int left = g.index(Math.max(0, cx - 1) * top, cy * top);
                int right = g.index(Math.min(coarseWidth - 1, cx + 1) * top, cy * top);
                int up = g.index(cx * top, Math.max(0, cy - 1) * top);
                int down = g.index(cx * top, Math.min(coarseHeight - 1, cy + 1) * top);
                float r = g.displayRed[p] - 0.25f * (g.displayRed[left] + g.displayRed[right] + g.displayRed[up]
                    + g.displayRed[down]);
                float gr = g.displayGreen[p] - 0.25f * (g.displayGreen[left] + g.displayGreen[right]
                    + g.displayGreen[up] + g.displayGreen[down]);
                float b = g.displayBlue[p] - 0.25f * (g.displayBlue[left] + g.displayBlue[right] + g.displayBlue[up]
                    + g.displayBlue[down]);
                dev[cx + cy * coarseWidth] = Math.abs(r) + Math.abs(gr) + Math.abs(b);
            }
        }
        devGrid = g;
        devStep = top;
    }

    /** Coarse index of (cx, cy), clamped to the coarse grid. */
    private int coarse(int cx, int cy) {
        int x = Math.max(0, Math.min(coarseWidth - 1, cx));
        int y = Math.max(0, Math.min(coarseHeight - 1, cy));
        return x + y * coarseWidth;
    }

    private int gridIndex(SampleGrid g, int top, int coarse) {
        return g.index((coarse % coarseWidth) * top, (coarse / coarseWidth) * top);
    }

    /** Features 6-9 from the parent's 3x3 points. */
    private static void parent(Node node, double[] out, int at) {
        SampleGrid g = node.grid;
        int s = node.step;
        int parentStep = 2 * s;
        int px = node.x - node.x % parentStep;
        int py = node.y - node.y % parentStep;
        // The 3x3 points, row by row: p(i, j) = (px + i s, py + j s).
        int p00 = g.index(px, py);
        int p10 = g.index(px + s, py);
        int p20 = g.index(px + 2 * s, py);
        int p01 = g.index(px, py + s);
        int p11 = g.index(px + s, py + s);
        int p21 = g.index(px + 2 * s, py + s);
        int p02 = g.index(px, py + 2 * s);
        int p12 = g.index(px + s, py + 2 * s);
        int p22 = g.index(px + 2 * s, py + 2 * s);
        float top = gain(g, p10, p00, p20);
        float left = gain(g, p01, p00, p02);
        float right = gain(g, p21, p20, p22);
        float bottom = gain(g, p12, p02, p22);
        float centre = Math.abs(g.displayRed[p11] - 0.25f * (g.displayRed[p00] + g.displayRed[p20]
                + g.displayRed[p02] + g.displayRed[p22]))
            + Math.abs(g.displayGreen[p11] - 0.25f * (g.displayGreen[p00] + g.displayGreen[p20]
                + g.displayGreen[p02] + g.displayGreen[p22]))
            + Math.abs(g.displayBlue[p11] - 0.25f * (g.displayBlue[p00] + g.displayBlue[p20]
                + g.displayBlue[p02] + g.displayBlue[p22]));
        out[at] = (top + left + right + bottom + centre) / 5.0;
        out[at + 1] = Math.max(Math.max(Math.max(top, left), Math.max(right, bottom)), centre);
        float s00 = spread(g, p00, p10, p01, p11);
        float s10 = spread(g, p10, p20, p11, p21);
        float s01 = spread(g, p01, p11, p02, p12);
        float s11 = spread(g, p11, p21, p12, p22);
        int childX = (node.x - px) / s;
        int childY = (node.y - py) / s;
        int child = childX + 2 * childY;
        float own = child == 0 ? s00 : child == 1 ? s10 : child == 2 ? s01 : s11;
        float sum = s00 + s10 + s01 + s11;
        out[at + 2] = sum > 0 ? own / sum : 0.25;
        out[at + 3] = child;
    }

    /** Distance of edge midpoint m from the mean of the edge's ends a and b. */
    private static float gain(SampleGrid g, int m, int a, int b) {
        return Math.abs(g.displayRed[m] - 0.5f * (g.displayRed[a] + g.displayRed[b]))
            + Math.abs(g.displayGreen[m] - 0.5f * (g.displayGreen[a] + g.displayGreen[b]))
            + Math.abs(g.displayBlue[m] - 0.5f * (g.displayBlue[a] + g.displayBlue[b]));
    }

    /** Largest distance between two of a node's four corners. */
    private static float spread(SampleGrid g, int a, int b, int c, int d) {
        return Math.max(Math.max(Math.max(g.displayDistance(a, b), g.displayDistance(a, c)),
            Math.max(g.displayDistance(a, d), g.displayDistance(b, c))),
            Math.max(g.displayDistance(b, d), g.displayDistance(c, d)));
    }
}
