package org.lass.hard;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.IntRange;
import org.lass.features.FeatureExtractor;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.features.NodeLabel;
import org.lass.grid.Node;
import org.lass.grid.SampleGrid;
import org.sunflow.core.Instance;
import org.sunflow.core.Shader;
import org.sunflow.core.shader.ConstantShader;

/**
 * Properties of the pure parts under hard input: node labels, bilinear fill and feature extraction,
 * for any sample values including NaN and infinities. (The metrics have their own properties in
 * {@code org.lass.metrics.MetricsPropertiesTest}.)
 */
class HardPropertiesTest {
    private static final int TRIES = 300;
    private static final Instance[] INSTANCES = {null, new Instance(), new Instance()};
    private static final Shader[] SHADERS = {null, new ConstantShader(), new ConstantShader()};

    /** Any float a shader might return: ordinary radiance, huge and tiny values, negatives, NaN, infinities. */
    @Provide
    Arbitrary<Float> radiance() {
        return Arbitraries.oneOf(
            Arbitraries.floats().between(0, 2),
            Arbitraries.floats().between(-1e30f, 1e30f),
            Arbitraries.of(Float.NaN, Float.POSITIVE_INFINITY, Float.NEGATIVE_INFINITY, 0f, -0f, Float.MIN_VALUE,
                Float.MAX_VALUE, 50f));
    }

    @Provide
    Arbitrary<Integer> step() {
        return Arbitraries.of(1, 2, 4, 8, 16);
    }

    /** The values of every slot of one node's grid, as plain data so a failure prints them. */
    record Samples(int step, int level, float[] red, float[] green, float[] blue, float[] alpha, float[] normals,
                   int[] instance, int[] shader) {
        int size() {
            return (step + 1) * (step + 1);
        }

        SampleGrid grid() {
            SampleGrid g = new SampleGrid(step + 1, step + 1, 0, 0);
            for (int i = 0; i < size(); i++) {
                g.red[i] = red[i];
                g.green[i] = green[i];
                g.blue[i] = blue[i];
                g.alpha[i] = alpha[i];
                g.normalX[i] = normals[3 * i];
                g.normalY[i] = normals[3 * i + 1];
                g.normalZ[i] = normals[3 * i + 2];
                g.instance[i] = INSTANCES[instance[i]];
                g.shader[i] = SHADERS[shader[i]];
                g.state[i] = SampleGrid.SAMPLED;
                g.encodeDisplay(i);
            }
            return g;
        }

        Node node() {
            // A top-level node: its own corners are the coarse grid, so context features are defined.
            return new Node().set(grid(), 0, 0, step, level, 0.1f).topStep(step);
        }

        /** The same node mirrored or transposed: slot (x, y) takes the values of {@code source(x, y)}. */
        Samples transformed(String how) {
            int n = size();
            Samples t = new Samples(step, level, new float[n], new float[n], new float[n], new float[n],
                new float[3 * n], new int[n], new int[n]);
            for (int y = 0; y <= step; y++) {
                for (int x = 0; x <= step; x++) {
                    int sx = how.equals("x") ? step - x : how.equals("y") ? x : y;
                    int sy = how.equals("x") ? y : how.equals("y") ? step - y : x;
                    int to = x + y * (step + 1);
                    int from = sx + sy * (step + 1);
                    t.red[to] = red[from];
                    t.green[to] = green[from];
                    t.blue[to] = blue[from];
                    t.alpha[to] = alpha[from];
                    System.arraycopy(normals, 3 * from, t.normals, 3 * to, 3);
                    t.instance[to] = instance[from];
                    t.shader[to] = shader[from];
                }
            }
            return t;
        }

        @Override
        public String toString() {
            return "Samples(step=" + step + ", level=" + level + ", red=" + java.util.Arrays.toString(red)
                + ", green=" + java.util.Arrays.toString(green) + ", blue=" + java.util.Arrays.toString(blue)
                + ", alpha=" + java.util.Arrays.toString(alpha) + ", normals=" + java.util.Arrays.toString(normals)
                + ", instance=" + java.util.Arrays.toString(instance) + ", shader=" + java.util.Arrays.toString(shader) + ")";
        }
    }

    @Provide
    Arbitrary<Samples> samples() {
        return Combinators.combine(Arbitraries.of(1, 2, 4), Arbitraries.integers().between(-4, 5))
            .flatAs((step, level) -> {
                int n = (step + 1) * (step + 1);
                Arbitrary<float[]> channel = radiance().array(float[].class).ofSize(n);
                Arbitrary<float[]> alpha = Arbitraries.oneOf(Arbitraries.floats().between(0, 1), radiance())
                    .array(float[].class).ofSize(n);
                Arbitrary<float[]> normals = Arbitraries.oneOf(Arbitraries.floats().between(-1, 1), radiance())
                    .array(float[].class).ofSize(3 * n);
                Arbitrary<int[]> ids = Arbitraries.integers().between(0, 2).array(int[].class).ofSize(n);
                return Combinators.combine(List.of(channel, channel, channel, alpha, normals))
                    .flatAs(arrays -> Combinators.combine(ids, ids).as((inst, shad) -> new Samples(step, level,
                        (float[]) arrays.get(0), (float[]) arrays.get(1), (float[]) arrays.get(2), (float[]) arrays.get(3),
                        (float[]) arrays.get(4), inst, shad)));
            });
    }

    // --- labels

    @Property(tries = TRIES)
    void labelIsZeroOnAConstantNode(@ForAll("step") int step, @ForAll("radiance") float r, @ForAll("radiance") float g,
                                    @ForAll("radiance") float b) {
        SampleGrid grid = new SampleGrid(step + 1, step + 1, 0, 0);
        java.util.Arrays.fill(grid.red, r);
        java.util.Arrays.fill(grid.green, g);
        java.util.Arrays.fill(grid.blue, b);
        Node node = new Node().set(grid, 0, 0, step, 0, 0.1f);
        for (LabelKind kind : LabelKind.values()) {
            assertEquals(0.0, NodeLabel.score(kind, node), kind + " of a constant node");
            assertTrue(!new org.lass.features.LabelRule(kind, 0, 1).refine(node), "a constant node never needs refining, even at T = 0");
        }
    }

    @Property(tries = TRIES)
    void labelIsFiniteAndNonNegative(@ForAll("samples") Samples s) {
        Node node = s.node();
        for (LabelKind kind : LabelKind.values()) {
            double score = NodeLabel.score(kind, node);
            assertTrue(Double.isFinite(score) && score >= 0, kind + " score " + score);
            // Display-referred colours lie in [0, 1]: a mean changes by at most 3 (summed RGB), a squared error by 1.
            assertTrue(score <= (kind == LabelKind.MEAN ? 3 : 1), kind + " score " + score);
        }
    }

    // --- bilinear fill

    @Property(tries = TRIES)
    void fillIsExactOnAFiniteConstant(@ForAll("step") int step, @ForAll @IntRange(max = 16) int i,
                                      @ForAll @IntRange(max = 16) int j, @ForAll("finite") float value,
                                      @ForAll("finite") float alpha) {
        int fx = Math.min(i, step);
        int fy = Math.min(j, step);
        SampleGrid g = corners(step, value, value, value, value);
        java.util.Arrays.fill(g.alpha, alpha);
        int target = g.index(fx, fy);
        float ds = 1.0f / step;
        g.bilerp(target, g.index(0, 0), g.index(0, step), g.index(step, 0), g.index(step, step), fx * ds, fy * ds);
        // Sunflow's float order: four rounded products and three rounded sums. At a corner every weight is
        // 0 or 1, so the fill is exact; elsewhere it is within a few ulps (0.03 at (0, 3/8) gives 0.029999997).
        boolean corner = (fx == 0 || fx == step) && (fy == 0 || fy == step);
        String where = " at (" + fx + ", " + fy + ") of " + step;
        for (float[] channel : new float[][] {g.red, g.green, g.blue}) {
            assertEquals(value, channel[target], corner ? 0 : 4 * Math.ulp(value), "fill of " + value + where);
        }
        assertEquals(alpha, g.alpha[target], corner ? 0 : 4 * Math.ulp(alpha), "alpha" + where);
        assertEquals(SampleGrid.FILLED, g.state[target]);
    }

    @Property(tries = TRIES)
    void fillIsLinearOnALinearImage(@ForAll("step") int step, @ForAll @IntRange(max = 16) int i,
                                    @ForAll @IntRange(max = 16) int j,
                                    @ForAll("ordinary") float base, @ForAll("ordinary") float slopeX,
                                    @ForAll("ordinary") float slopeY) {
        int fx = Math.min(i, step);
        int fy = Math.min(j, step);
        // v(x, y) = base + slopeX x + slopeY y at the corners, in subpixel units.
        float v00 = base;
        float v10 = base + slopeX * step;
        float v01 = base + slopeY * step;
        float v11 = base + slopeX * step + slopeY * step;
        SampleGrid g = corners(step, v00, v01, v10, v11);
        int target = g.index(fx, fy);
        float ds = 1.0f / step;
        g.bilerp(target, g.index(0, 0), g.index(0, step), g.index(step, 0), g.index(step, step), fx * ds, fy * ds);
        double exact = (double) base + (double) slopeX * fx + (double) slopeY * fy;
        double scale = Math.abs(base) + (Math.abs(slopeX) + Math.abs(slopeY)) * step;
        assertEquals(exact, g.red[target], 4e-7 * scale + 1e-30, "linear fill at (" + fx + ", " + fy + ")");
    }

    /**
     * A non-finite constant does not survive the fill: NaN stays NaN, but +-infinity times a zero
     * corner weight is NaN, so only points strictly inside the node (every weight above 0) keep the
     * infinity; on the node's edges, and even at its corners, the fill is NaN. Sunflow's fill does
     * the same arithmetic.
     */
    @Property(tries = 100)
    void fillOfANonFiniteConstant(@ForAll("step") int step, @ForAll @IntRange(max = 16) int i,
                                  @ForAll @IntRange(max = 16) int j,
                                  @ForAll("nonFinite") float value) {
        int fx = Math.min(i, step);
        int fy = Math.min(j, step);
        SampleGrid g = corners(step, value, value, value, value);
        int target = g.index(fx, fy);
        float ds = 1.0f / step;
        g.bilerp(target, g.index(0, 0), g.index(0, step), g.index(step, 0), g.index(step, step), fx * ds, fy * ds);
        boolean inside = fx > 0 && fx < step && fy > 0 && fy < step;
        float expected = Float.isNaN(value) || !inside ? Float.NaN : value;
        assertEquals(expected, g.red[target], "fill of " + value + " at (" + fx + ", " + fy + ") of " + step);
    }

    @Provide
    Arbitrary<Float> finite() {
        return Arbitraries.oneOf(Arbitraries.floats().between(-1e30f, 1e30f), Arbitraries.floats().between(0, 2),
            Arbitraries.of(0f, -0f, Float.MIN_VALUE, Float.MAX_VALUE, -Float.MAX_VALUE, 1e-38f));
    }

    @Provide
    Arbitrary<Float> nonFinite() {
        return Arbitraries.of(Float.NaN, Float.POSITIVE_INFINITY, Float.NEGATIVE_INFINITY);
    }

    @Provide
    Arbitrary<Float> ordinary() {
        return Arbitraries.floats().between(-1000, 1000);
    }

    private static SampleGrid corners(int step, float v00, float v01, float v10, float v11) {
        SampleGrid g = new SampleGrid(step + 1, step + 1, 0, 0);
        set(g, g.index(0, 0), v00);
        set(g, g.index(0, step), v01);
        set(g, g.index(step, 0), v10);
        set(g, g.index(step, step), v11);
        return g;
    }

    private static void set(SampleGrid g, int i, float v) {
        g.red[i] = v;
        g.green[i] = v;
        g.blue[i] = v;
        g.alpha[i] = g.alpha[i] == 0 ? 1 : g.alpha[i];
        g.state[i] = SampleGrid.SAMPLED;
        g.encodeDisplay(i);
    }

    // --- features

    @Property(tries = TRIES)
    void everyFeatureIsFinite(@ForAll("samples") Samples s) {
        for (FeatureSet set : FeatureSet.values()) {
            FeatureSchema schema = FeatureSchema.of(set);
            double[] out = new double[schema.size()];
            int nonFinite = new FeatureExtractor(schema).extract(s.node(), out);
            for (int k = 0; k < out.length; k++) {
                assertTrue(Double.isFinite(out[k]), schema.names().get(k) + " = " + out[k]);
            }
            assertTrue(nonFinite >= 0 && nonFinite <= 4);
            for (int k = 1; k <= 12; k++) {
                assertTrue(out[k] >= 0 && out[k] <= 1, schema.names().get(k) + " = " + out[k]);
            }
        }
    }

    /**
     * Mirroring the node in x or y, or transposing it, keeps it a node: the colour features move
     * with their corners and everything symmetric in the corners stays the same.
     */
    @Property(tries = TRIES)
    void featuresFollowTheCornersUnderMirrorsAndTranspose(@ForAll("samples") Samples s) {
        FeatureSchema schema = FeatureSchema.of(FeatureSet.EXTENDED);
        FeatureExtractor extractor = new FeatureExtractor(schema);
        double[] original = new double[schema.size()];
        int nonFinite = extractor.extract(s.node(), original);
        // Corner order in the features: 00, 01, 10, 11. For each transform, the original corner now at each place.
        String[] transforms = {"x", "y", "t"};
        int[][] sourceCorner = {{2, 3, 0, 1}, {1, 0, 3, 2}, {0, 2, 1, 3}};
        for (int t = 0; t < transforms.length; t++) {
            double[] moved = new double[schema.size()];
            assertEquals(nonFinite, extractor.extract(s.transformed(transforms[t]).node(), moved));
            assertEquals(original[0], moved[0], "level");
            for (int corner = 0; corner < 4; corner++) {
                for (int ch = 0; ch < 3; ch++) {
                    assertEquals(original[1 + 3 * sourceCorner[t][corner] + ch], moved[1 + 3 * corner + ch],
                        transforms[t] + ": " + schema.names().get(1 + 3 * corner + ch));
                }
            }
            for (int k = 13; k < schema.size(); k++) {
                String name = schema.names().get(k);
                // alpha_count adds four floats, and float addition is not associative: equal up to rounding.
                double tolerance = name.equals("alpha_count") ? 1e-6 * Math.max(1, Math.abs(original[k])) : 0;
                assertEquals(original[k], moved[k], tolerance, transforms[t] + ": " + name);
            }
        }
    }
}
