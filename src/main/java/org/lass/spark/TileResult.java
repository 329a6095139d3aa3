package org.lass.spark;

import java.io.Serializable;
import java.util.List;

/**
 * What a task sends back: its buckets' pixels and counters, or the one-line reason it failed
 * (a scene or model error on the executor, reported by the driver instead of a Spark stack trace).
 *
 * @param task the task's index
 * @param tiles the buckets' pixels (empty on failure)
 * @param error null, or why the task failed
 * @param executor the executor's id and host
 * @param samplesTaken lass's grid samples traced
 * @param eyeRays Sunflow's eye rays
 * @param totalRays Sunflow's rays of all kinds
 * @param renderNanos wall time of the task's render call (scene load excluded)
 * @param loadNanos wall time of loading the scene on the executor
 */
record TileResult(int task, List<Tile> tiles, String error, String executor, long samplesTaken, long eyeRays,
                  long totalRays, long renderNanos, long loadNanos)
    implements Serializable {
}
