package org.lass.spark;

import java.nio.file.Path;
import java.util.List;
import java.util.TreeMap;

import org.lass.render.BucketRender;
import org.lass.render.RenderResult;
import org.lass.render.SparkResult;
import org.lass.sampling.LassSampler;
import org.lass.scene.SceneSettings;

/** A Spark frame's typed result: the image, its rays and what Spark did, summed from the tasks' results. */
final class SparkFrameResult {
    private SparkFrameResult() {
    }

    /**
     * The frame's typed result: the image, its rays and what Spark did. {@code t} holds the frame's
     * instants: start, checked, Spark started, executors up, rendered, written; {@code stored} the
     * model store's part ({@code --store}), or null.
     */
    static RenderResult of(BucketRender render, BucketRender.Plan plan, String master,
                           List<TileTask> tasks, List<TileResult> results, SceneBundle bundle,
                           ShippedFile model, long[] t, SparkResult.DriverLearning learning,
                           List<SparkResult.FailedAttempt> failed, Path output, RenderResult.Stored stored) {
        SceneSettings s = plan.settings();
        double pixels = (double) s.width() * s.height();
        TileResult.Rays rays = TileResult.Rays.NONE;
        long renderNanos = 0;
        long loadNanos = 0;
        TreeMap<String, SparkResult.Executor> executors = new TreeMap<>();
        for (TileResult r : results) {
            rays = rays.plus(r.rays());
            renderNanos += r.renderNanos();
            loadNanos += r.loadNanos();
            SparkResult.Executor executor = new SparkResult.Executor(r.executorId(), r.host());
            executors.put(executor.name(), executor);
        }
        SparkResult.Shipped shipped = bundle == null ? null : new SparkResult.Shipped(bundle.files(), bundle.size(),
            model == null ? null : model.size());
        SparkResult.Stages stages = new SparkResult.Stages(seconds(t[1] - t[0]), seconds(t[2] - t[1]),
            seconds(t[3] - t[2]), seconds(t[4] - t[3]), loadNanos / 1e9, renderNanos / 1e9, seconds(t[5] - t[4]));
        SparkResult spark = new SparkResult(master, plan.policy(), List.copyOf(executors.values()),
            new SparkResult.Tasks(tasks.size(), plan.buckets(), plan.bucketsX(), plan.bucketsY(), s.bucketSize()),
            shipped, stages, learning, failed.size(), failed.isEmpty() ? null : failed.get(0), stored);
        RenderResult.Samples samples = new RenderResult.Samples(rays.eye() / pixels, rays.eye(), rays.shadow(),
            rays.reflection(), rays.glossy(), rays.refraction(), rays.total());
        return new RenderResult(null, render.scene().toString(), s.width(), s.height(), LassSampler.NAME, s.aaMin(),
            s.aaMax(), s.filter(), samples, t[5] - t[0], null, null, RenderResult.Files.NONE.withImage(output.toString()),
            spark);
    }

    private static double seconds(long nanos) {
        return nanos / 1e9;
    }
}
