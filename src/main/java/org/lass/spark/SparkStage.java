package org.lass.spark;

import java.util.List;

import org.apache.spark.api.java.JavaSparkContext;
import org.apache.spark.scheduler.SparkListener;
import org.apache.spark.scheduler.SparkListenerTaskEnd;
import org.lass.scene.SunflowLog;

/**
 * Runs one stage (one Spark job) of tile tasks and collects what failed: Spark's own failure, a
 * lost executor ({@link ExecutorWatch}) or a task's own error, each as one {@link SparkFailure};
 * the driver's progress bar counts the buckets of the tasks that finish.
 */
final class SparkStage {
    private SparkStage() {
    }

    /** Runs one job of tasks; a task's own error (scene, model) ends the render with that line. */
    static List<TileResult> run(JavaSparkContext sc, List<TileTask> tasks, RenderTiles function, int bucketsBefore) {
        Progress progress = new Progress(tasks, bucketsBefore);
        sc.sc().addSparkListener(progress);
        List<TileResult> results;
        ExecutorWatch watch = ExecutorWatch.of(sc.sc());
        try {
            java.util.function.Supplier<List<TileResult>> job = () -> sc.parallelize(tasks, tasks.size()).map(function).collect();
            results = watch == null ? job.get() : watch.during(job);
        } catch (Exception e) { // Scala throws SparkException unchecked
            if (watch != null && watch.cause() != null) {
                throw new SparkFailure(watch.cause(), e);
            }
            throw new SparkFailure("the Spark job failed: " + SparkFailure.sparkMessage(e), e);
        } finally {
            sc.sc().removeSparkListener(progress);
        }
        List<String> errors = results.stream().filter(r -> r.error() != null).map(TileResult::error).toList();
        if (!errors.isEmpty()) {
            throw new SparkFailure(errors.get(0) + (errors.size() > 1 ? " (" + (errors.size() - 1)
                + " more tasks failed)" : ""), null);
        }
        return results;
    }

    /** Buckets done on the driver's progress bar, as tasks finish. */
    private static final class Progress extends SparkListener {
        private final int[] bucketsPerTask;
        private final boolean[] done;
        private int buckets;

        Progress(List<TileTask> tasks, int bucketsBefore) {
            buckets = bucketsBefore;
            bucketsPerTask = new int[tasks.size()];
            done = new boolean[tasks.size()];
            for (TileTask task : tasks) {
                bucketsPerTask[task.index()] = task.buckets().length;
            }
        }

        @Override
        public synchronized void onTaskEnd(SparkListenerTaskEnd end) {
            int index = end.taskInfo().index();
            if (end.taskInfo().successful() && index >= 0 && index < done.length && !done[index]) {
                done[index] = true;
                buckets += bucketsPerTask[index];
                SunflowLog.install().taskUpdate(buckets);
            }
        }
    }
}
