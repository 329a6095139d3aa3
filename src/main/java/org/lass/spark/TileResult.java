package org.lass.spark;

import java.io.Serializable;
import java.util.List;

import org.lass.sampling.QualityProbes;
import org.lass.scene.RenderStats;

/**
 * What a task sends back: its buckets' pixels and counters, or the one-line reason it failed
 * (a scene or model error on the executor, reported by the driver instead of a Spark stack trace).
 *
 * @param task the task's index
 * @param tiles the buckets' pixels (empty on failure)
 * @param error null, or why the task failed
 * @param executorId the executor's id ({@code driver} in local mode)
 * @param host the executor's host name
 * @param samplesTaken lass's grid samples traced
 * @param rays Sunflow's ray counters of the task's render
 * @param renderNanos wall time of the task's render call (scene load excluded)
 * @param loadNanos wall time of loading the scene on the executor
 * @param probes each bucket's probes, for a wave of a render to a quality; else null
 */
record TileResult(int task, List<Tile> tiles, String error, String executorId, String host, long samplesTaken,
                  Rays rays, long renderNanos, long loadNanos, List<QualityProbes.Bucket> probes)
    implements Serializable {

    /** Sunflow's ray counters of one render call, by kind. */
    record Rays(long eye, long shadow, long reflection, long glossy, long refraction, long total)
        implements Serializable {
        static final Rays NONE = new Rays(0, 0, 0, 0, 0, 0);

        static Rays of(RenderStats stats) {
            return new Rays(stats.eyeRays(), stats.shadowRays(), stats.reflectionRays(), stats.glossyRays(),
                stats.refractionRays(), stats.totalRays());
        }

        Rays plus(Rays other) {
            return new Rays(eye + other.eye, shadow + other.shadow, reflection + other.reflection,
                glossy + other.glossy, refraction + other.refraction, total + other.total);
        }
    }
}
