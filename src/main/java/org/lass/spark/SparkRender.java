package org.lass.spark;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;

import org.apache.spark.SparkConf;
import org.apache.spark.api.java.JavaSparkContext;
import org.apache.spark.broadcast.Broadcast;
import org.lass.render.BucketRender;
import org.lass.render.Io;
import org.lass.render.RenderResult;
import org.lass.render.SparkResult;
import org.lass.render.UsageException;
import org.lass.scene.ImageFile;
import org.lass.scene.SunflowLog;

/**
 * The driver of {@code lass spark}: checks the flags and the scene here, starts Spark, ships the
 * scene folder and the model (broadcasts), runs one task per group of buckets, assembles the
 * returned pixels in a display that writes the image atomically, and gives each frame's typed
 * result (the time of each stage, the executors used, the attempts Spark retried) to be printed.
 *
 * <p>This class is the frame loop; the parts are {@link SparkStart} (starting Spark, awaiting
 * executors), {@link SparkStage} (one stage of tasks and its failures), {@link LearnStages} (the
 * {@code --learn} and {@code --quality} stages), {@link TileAssembly} (the frame's image) and
 * {@link SparkFrameResult} (its typed result).
 */
final class SparkRender {
    private SparkRender() {
    }

    /**
     * Renders the command's job on Spark and hands each frame's result to {@code printed} as the
     * frame is written (one per frame of {@code -anim}, in order); returns them.
     */
    static List<RenderResult> run(SparkCommand command, Io io, Consumer<RenderResult> printed) {
        List<RenderResult> frameResults = new ArrayList<>();
        SparkStart.quietSparkLogs();
        long start = System.nanoTime();
        BucketRender render = BucketRender.of(command.job());
        if (render.output() == null) {
            throw new UsageException("lass spark needs -o FILE: the driver writes the assembled image there");
        }
        SunflowLog.install().verbosity(render.verbosity()).stream(io.err())
            .progress(render.progress() || System.console() != null);
        int[] frames = render.frames();
        BucketRender.Plan firstPlan = render.plan(io.err(), frames[0]);
        ImageFile firstOutput = ImageFile.create(render.output(frames[0]));
        try {
            SceneBundle bundle = command.sharedFs ? null : SceneBundle.of(render.scene());
            ShippedFile model = command.sharedFs || render.model() == null ? null : ShippedFile.of(render.model());
            long checked = System.nanoTime();
            SparkConf conf = SparkStart.conf(command, render);
            String master = conf.get("spark.master");
            JavaSparkContext sc = SparkStart.startSpark(conf, master, command.executorTimeout);
            try {
                ExecutorWatch watch = ExecutorWatch.install(sc.sc(), master, command.executorTimeout);
                if (render.verbosity() >= 3) {
                    sc.setLogLevel(render.verbosity() >= 4 ? "INFO" : "WARN");
                }
                long started = System.nanoTime();
                SparkStart.awaitExecutors(sc, master, Math.max(1, command.executorTimeout
                    - (int) ((System.nanoTime() - checked) / 1_000_000_000L)));
                long executorsUp = System.nanoTime();
                int parallelism = Math.max(1, sc.defaultParallelism());
                int tileCount = command.tiles != null ? command.tiles : 3 * parallelism;
                Broadcast<SceneBundle> sceneBroadcast = bundle == null ? null : sc.broadcast(bundle);
                Broadcast<ShippedFile> modelBroadcast = model == null ? null : sc.broadcast(model);
                Path sceneAbsolute = render.scene().toAbsolutePath().normalize();
                String sharedModel = render.model() == null ? null : render.model().toAbsolutePath().toString();
                for (int i = 0; i < frames.length; i++) {
                    int frame = frames[i];
                    long frameStart = System.nanoTime();
                    BucketRender.Plan plan = i == 0 ? firstPlan : render.plan(io.err(), frame);
                    ImageFile output = i == 0 ? firstOutput : ImageFile.create(render.output(frame));
                    int failedBefore = watch.failedAttempts().size();
                    try {
                        List<TileTask> tasks;
                        List<TileResult> results = new ArrayList<>();
                        LearnStages.Outcome learning = null;
                        long planned = System.nanoTime();
                        SunflowLog.install().taskStart("Rendering", 0, plan.buckets());
                        try {
                            if (!render.learning()) {
                                tasks = TileTask.split(plan.buckets(), tileCount);
                                RenderTiles function = new RenderTiles(render.taskJob(), sceneBroadcast, modelBroadcast,
                                    sceneAbsolute.toString(), sharedModel, sceneAbsolute.getParent().toString(),
                                    plan.bucketsX(), plan.bucketsY(), render.verbosity(), BucketRender.Stage.RENDER, 0,
                                    frame, 0, 0);
                                results.addAll(SparkStage.run(sc, tasks, function, 0));
                            } else {
                                tasks = new ArrayList<>();
                                learning = LearnStages.learn(sc, render, plan, sceneBroadcast, sceneAbsolute, tileCount,
                                    frame, tasks, results);
                            }
                        } finally {
                            SunflowLog.install().taskStop();
                        }
                        long rendered = System.nanoTime();
                        TileAssembly.assemble(results, plan.settings(), output);
                        output.commit();
                        if (learning != null && render.saveModelTarget() != null && learning.model() != null) {
                            LearnStages.saveModel(learning.model(), render.saveModelTarget());
                        }
                        // --store: a miss's model goes to the store only once the image is written, as locally.
                        RenderResult.Stored stored = learning == null ? null : render.storeOnDriver(io.err());
                        long written = System.nanoTime();
                        long[] t = i == 0 ? new long[] {start, checked, started, executorsUp, rendered, written}
                            : new long[] {frameStart, planned, planned, planned, rendered, written};
                        List<SparkResult.FailedAttempt> failed = watch.failedAttempts();
                        List<SparkResult.FailedAttempt> retried = failed.subList(failedBefore, failed.size());
                        RenderResult result = SparkFrameResult.of(render, plan, master, tasks, results, bundle, model, t,
                            learning == null ? null : learning.report(),
                            retried, render.output(frame), stored);
                        if (render.animation()) {
                            result = result.withFrame(new RenderResult.Frame(frame, frames[0], frames[frames.length - 1]));
                        }
                        frameResults.add(result);
                        printed.accept(result);
                    } finally {
                        output.close();
                    }
                }
            } finally {
                sc.stop();
            }
        } finally {
            firstOutput.close();
        }
        return List.copyOf(frameResults);
    }
}
