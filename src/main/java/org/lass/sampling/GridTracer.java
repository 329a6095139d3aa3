package org.lass.sampling;

import org.lass.grid.SampleGrid;
import org.sunflow.core.IntersectionState;
import org.sunflow.core.Scene;
import org.sunflow.core.ShadingState;
import org.sunflow.image.Color;
import org.sunflow.math.QMC;
import org.sunflow.math.Vector3;

/**
 * Sunflow's bucket sampler at the grid points, for one render thread: lays out a grid (every
 * subpixel corner's raster position, QMC index and jitter) and traces its points, with Sunflow's
 * arithmetic in Sunflow's order, so a point gives the same bits whoever asks for it. Also copies a
 * point traced elsewhere (full depth, a learning patch) as tracing it here would have set it.
 */
final class GridTracer {
    private final SamplerSettings settings;
    private final Scene scene;
    private final IntersectionState istate = new IntersectionState();

    /** A tracer of {@code scene}; null for one that only lays out and copies (replays). */
    GridTracer(SamplerSettings settings, Scene scene) {
        this.settings = settings;
        this.scene = scene;
    }

    /** The ray statistics of this thread's traces, for the scene's totals. */
    IntersectionState intersectionState() {
        return istate;
    }

    /** A grid of gw x gh points whose point (0, 0) is subpixel (sx0, sy0); nothing sampled yet. */
    SampleGrid layout(int gw, int gh, int sx0, int sy0) {
        SamplerSettings s = settings;
        SampleGrid g = new SampleGrid(gw, gh, sx0, sy0);
        float invSubpixel = 1.0f / s.subpixelsPerPixel;
        for (int y = 0, index = 0; y < gh; y++) {
            for (int x = 0; x < gw; x++, index++) {
                int sx = sx0 + x;
                int sy = sy0 + y;
                int j = sx & (s.sigmaLength - 1);
                int k = sy & (s.sigmaLength - 1);
                int qmc = (j << s.sigmaOrder) + QMC.sigma(k, s.sigmaOrder);
                float dx = s.useJitter ? (float) QMC.halton(0, k) : 0.5f;
                float dy = s.useJitter ? (float) QMC.halton(0, j) : 0.5f;
                float rx = (sx + dx) * invSubpixel;
                float ry = (sy + dy) * invSubpixel;
                ry = s.imageHeight - ry;
                g.rasterX[index] = rx;
                g.rasterY[index] = ry;
                g.qmcIndex[index] = qmc;
                g.normalX[index] = 1f;
                g.normalY[index] = 1f;
                g.normalZ[index] = 1f;
            }
        }
        return g;
    }

    /** Traces grid point i as Sunflow's bucket sampler would. */
    void trace(SampleGrid g, int i) {
        float x = g.rasterX[i];
        float y = g.rasterY[i];
        int qmc = g.qmcIndex[i];
        double q0 = QMC.halton(1, qmc);
        double q1 = QMC.halton(2, qmc);
        double q2 = QMC.halton(3, qmc);
        int n = settings.samplesPerPoint;
        if (n > 1) {
            // Several rays per point: colours and coverage add up; no instance, shader or normal is kept.
            float r = 0f;
            float gr = 0f;
            float b = 0f;
            // Sunflow resets the colour of a filled point it traces, but not its coverage: the rays'
            // hits add to the interpolated alpha. Mirrored only where Sunflow's bytes are the promise.
            float a = settings.sunflowCoverage && g.state[i] == SampleGrid.FILLED ? g.alpha[i] : 0f;
            double inv = 1.0 / n;
            for (int k = 0; k < n; k++) {
                ShadingState state;
                if (k == 0) {
                    state = scene.getRadiance(istate, x, y, q1, q2, q0, qmc, 4, null);
                } else {
                    double time = QMC.mod1(q0 + k * inv);
                    double lensU = QMC.mod1(q1 + QMC.halton(0, k));
                    double lensV = QMC.mod1(q2 + QMC.halton(1, k));
                    state = scene.getRadiance(istate, x, y, lensU, lensV, time, qmc + k, 4, null);
                }
                if (state != null) {
                    float[] c = state.getResult().getRGB();
                    r += c[0];
                    gr += c[1];
                    b += c[2];
                    a += state.getInstance() == null ? 0 : 1;
                }
            }
            float scale = (float) inv;
            g.red[i] = r * scale;
            g.green[i] = gr * scale;
            g.blue[i] = b * scale;
            g.alpha[i] = a * scale;
        } else {
            ShadingState state = scene.getRadiance(istate, x, y, q1, q2, q0, qmc, 4, null);
            if (state == null) {
                g.red[i] = 0f;
                g.green[i] = 0f;
                g.blue[i] = 0f;
            } else {
                Color c = state.getResult();
                float[] rgb = c.getRGB();
                g.red[i] = rgb[0];
                g.green[i] = rgb[1];
                g.blue[i] = rgb[2];
                g.shader[i] = state.getShader();
                g.instance[i] = state.getInstance();
                Vector3 normal = state.getNormal();
                if (normal != null) {
                    g.normalX[i] = normal.x;
                    g.normalY[i] = normal.y;
                    g.normalZ[i] = normal.z;
                }
                g.alpha[i] = state.getInstance() == null ? 0 : 1;
            }
        }
        g.encodeDisplay(i);
        g.state[i] = SampleGrid.SAMPLED;
    }

    /**
     * Copies point f of {@code from} into point {@code to} of {@code into}, as tracing it there would
     * have set it (with {@link SamplerSettings#sunflowCoverage}, a filled point keeps its coverage).
     */
    void copyTraced(SampleGrid into, SampleGrid from, int f, int to) {
        float filledAlpha = into.alpha[to];
        boolean wasFilled = into.state[to] == SampleGrid.FILLED;
        into.copySample(from, f, to);
        if (wasFilled && settings.sunflowCoverage && settings.samplesPerPoint > 1) {
            into.alpha[to] = retracedAlpha(filledAlpha, from.alpha[f]);
        }
    }

    /**
     * The alpha Sunflow gives a filled point traced with several rays per point, from its filled
     * alpha and the alpha of the same point traced fresh (hits / n): the hits added one by one to
     * the filled value, then scaled, in Sunflow's float order.
     */
    private float retracedAlpha(float filledAlpha, float freshAlpha) {
        int n = settings.samplesPerPoint;
        int hits = Math.round(freshAlpha * n);
        float a = filledAlpha;
        for (int k = 0; k < hits; k++) {
            a += 1f;
        }
        return a * (float) (1.0 / n);
    }
}
