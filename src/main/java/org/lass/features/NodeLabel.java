package org.lass.features;

import org.lass.grid.DisplayColour;
import org.lass.grid.Node;
import org.lass.grid.SampleGrid;

/**
 * A node's label from its full-depth samples: how much the pixel would change if the node were
 * refined instead of filled from its corners. Works on a grid where every point of the node is
 * sampled, in display-referred colour.
 *
 * <ul>
 * <li>{@link LabelKind#MEAN}: the node's colour unrefined is the mean of its bilinear fill over its
 * (s+1)^2 grid points, which equals the mean of its four corners; its colour at full depth is the
 * mean of its (s+1)^2 samples. The score is the summed absolute RGB difference of the two.</li>
 * <li>{@link LabelKind#MSE}: the mean, over the node's grid points and the three channels, of the
 * squared difference between the bilinear fill and the full-depth sample.</li>
 * </ul>
 * The label is "refine" when the score exceeds the threshold of the node's level ({@link LabelRule}).
 */
public final class NodeLabel {
    private NodeLabel() {
    }

    public static double score(LabelKind kind, Node node) {
        SampleGrid g = node.grid;
        int s = node.step;
        int c00 = node.corner00();
        int c01 = node.corner01();
        int c10 = node.corner10();
        int c11 = node.corner11();
        double[] corner = new double[12];
        fill(g, c00, corner, 0);
        fill(g, c01, corner, 3);
        fill(g, c10, corner, 6);
        fill(g, c11, corner, 9);
        double inv = 1.0 / s;
        double sumR = 0;
        double sumG = 0;
        double sumB = 0;
        double sq = 0;
        for (int j = 0; j <= s; j++) {
            double fy = j * inv;
            for (int i = 0; i <= s; i++) {
                double fx = i * inv;
                int p = g.index(node.x + i, node.y + j);
                double r = DisplayColour.encode(g.red[p]);
                double gr = DisplayColour.encode(g.green[p]);
                double b = DisplayColour.encode(g.blue[p]);
                sumR += r;
                sumG += gr;
                sumB += b;
                if (kind == LabelKind.MSE) {
                    double k00 = (1 - fx) * (1 - fy);
                    double k01 = (1 - fx) * fy;
                    double k10 = fx * (1 - fy);
                    double k11 = fx * fy;
                    for (int ch = 0; ch < 3; ch++) {
                        double fill = k00 * corner[ch] + k01 * corner[3 + ch] + k10 * corner[6 + ch] + k11 * corner[9 + ch];
                        double v = ch == 0 ? r : (ch == 1 ? gr : b);
                        sq += (fill - v) * (fill - v);
                    }
                }
            }
        }
        double n = (double) (s + 1) * (s + 1);
        if (kind == LabelKind.MSE) {
            return sq / (3 * n);
        }
        double meanR = (corner[0] + corner[3] + corner[6] + corner[9]) / 4;
        double meanG = (corner[1] + corner[4] + corner[7] + corner[10]) / 4;
        double meanB = (corner[2] + corner[5] + corner[8] + corner[11]) / 4;
        return Math.abs(meanR - sumR / n) + Math.abs(meanG - sumG / n) + Math.abs(meanB - sumB / n);
    }

    private static void fill(SampleGrid g, int i, double[] out, int at) {
        out[at] = DisplayColour.encode(g.red[i]);
        out[at + 1] = DisplayColour.encode(g.green[i]);
        out[at + 2] = DisplayColour.encode(g.blue[i]);
    }
}
