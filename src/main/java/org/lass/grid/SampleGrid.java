package org.lass.grid;

import org.sunflow.core.Instance;
import org.sunflow.core.Shader;

/**
 * The subpixel-corner samples of one bucket, stored as parallel arrays (one slot per grid point).
 *
 * <p>Layout and positions follow Sunflow's bucket sampler: the grid covers the bucket's pixels in
 * subpixels plus the filter's border, rounded up to the largest node size, plus one row and column
 * of corners. A slot is <em>sampled</em> when a ray was traced for it, <em>filled</em> when it holds
 * a bilinear interpolation, or empty. Colours are linear radiance as Sunflow returns it.
 */
public final class SampleGrid {
    /** Bytes a grid point takes: 13 floats, an index and a state byte, with the arrays' slack. */
    public static final int BYTES_PER_POINT = 60;
    public static final byte EMPTY = 0;
    public static final byte FILLED = 1;
    public static final byte SAMPLED = 2;

    /** Width and height in grid points. */
    public final int width;
    public final int height;
    /** Subpixel coordinates of grid point (0, 0), in the image's subpixel lattice. */
    public final int originX;
    public final int originY;

    public final float[] rasterX;
    public final float[] rasterY;
    /** QMC sample index of each grid point. */
    public final int[] qmcIndex;
    public final float[] red;
    public final float[] green;
    public final float[] blue;
    public final float[] alpha;
    public final float[] normalX;
    public final float[] normalY;
    public final float[] normalZ;
    /**
     * Display-referred colour of each sampled point ({@link DisplayColour#encodeFast}), set once when
     * the point is sampled ({@link #encodeDisplay}) so that features read it instead of encoding
     * the same sample again for every node that touches it. Undefined for filled points.
     */
    public final float[] displayRed;
    public final float[] displayGreen;
    public final float[] displayBlue;
    public final Instance[] instance;
    public final Shader[] shader;
    public final byte[] state;

    public SampleGrid(int width, int height, int originX, int originY) {
        if (width < 1 || height < 1) {
            throw new IllegalArgumentException("grid must be at least 1x1, got " + width + "x" + height);
        }
        this.width = width;
        this.height = height;
        this.originX = originX;
        this.originY = originY;
        int n = width * height;
        rasterX = new float[n];
        rasterY = new float[n];
        qmcIndex = new int[n];
        red = new float[n];
        green = new float[n];
        blue = new float[n];
        alpha = new float[n];
        normalX = new float[n];
        normalY = new float[n];
        normalZ = new float[n];
        displayRed = new float[n];
        displayGreen = new float[n];
        displayBlue = new float[n];
        instance = new Instance[n];
        shader = new Shader[n];
        state = new byte[n];
    }

    public int size() {
        return width * height;
    }

    public int index(int x, int y) {
        return x + y * width;
    }

    public boolean isSampled(int i) {
        return state[i] == SAMPLED;
    }

    /** Index of the first grid point that was not traced, or -1 when all were (a full-depth grid). */
    public int firstUnsampled() {
        for (int i = 0; i < state.length; i++) {
            if (state[i] != SAMPLED) {
                return i;
            }
        }
        return -1;
    }

    /** Sets the display-referred colour of slot i from its linear colour (call once it is sampled). */
    public void encodeDisplay(int i) {
        displayRed[i] = DisplayColour.encodeFast(red[i]);
        displayGreen[i] = DisplayColour.encodeFast(green[i]);
        displayBlue[i] = DisplayColour.encodeFast(blue[i]);
    }

    /** Summed absolute difference of the display colours of slots a and b. */
    public float displayDistance(int a, int b) {
        return Math.abs(displayRed[a] - displayRed[b]) + Math.abs(displayGreen[a] - displayGreen[b])
            + Math.abs(displayBlue[a] - displayBlue[b]);
    }

    /** Whether the slot holds a colour (sampled or filled). */
    public boolean hasColour(int i) {
        return state[i] != EMPTY;
    }

    /** Copies every field of slot {@code from} in {@code source} into slot {@code to} of this grid. */
    public void copySample(SampleGrid source, int from, int to) {
        red[to] = source.red[from];
        green[to] = source.green[from];
        blue[to] = source.blue[from];
        alpha[to] = source.alpha[from];
        normalX[to] = source.normalX[from];
        normalY[to] = source.normalY[from];
        normalZ[to] = source.normalZ[from];
        displayRed[to] = source.displayRed[from];
        displayGreen[to] = source.displayGreen[from];
        displayBlue[to] = source.displayBlue[from];
        instance[to] = source.instance[from];
        shader[to] = source.shader[from];
        state[to] = source.state[from];
    }

    /**
     * Fills slot {@code target} with the bilinear interpolation of four corner slots, at fractional
     * position (fx, fy) from corner 00. The arithmetic order matches Sunflow's so that results are
     * bit-identical.
     */
    public void bilerp(int target, int c00, int c01, int c10, int c11, float fx, float fy) {
        float k00 = (1.0f - fx) * (1.0f - fy);
        float k01 = (1.0f - fx) * fy;
        float k10 = fx * (1.0f - fy);
        float k11 = fx * fy;
        red[target] = lerp4(red, c00, c01, c10, c11, k00, k01, k10, k11);
        green[target] = lerp4(green, c00, c01, c10, c11, k00, k01, k10, k11);
        blue[target] = lerp4(blue, c00, c01, c10, c11, k00, k01, k10, k11);
        alpha[target] = k00 * alpha[c00] + k01 * alpha[c01] + k10 * alpha[c10] + k11 * alpha[c11];
        state[target] = FILLED;
    }

    private static float lerp4(float[] v, int c00, int c01, int c10, int c11,
                               float k00, float k01, float k10, float k11) {
        float s = k00 * v[c00];
        s += k01 * v[c01];
        s += k10 * v[c10];
        s += k11 * v[c11];
        return s;
    }
}
