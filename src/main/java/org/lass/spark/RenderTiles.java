package org.lass.spark;

import java.net.InetAddress;
import java.nio.file.Path;
import java.util.List;

import org.apache.spark.SparkEnv;
import org.apache.spark.TaskContext;
import org.apache.spark.api.java.function.Function;
import org.apache.spark.broadcast.Broadcast;
import org.lass.render.BucketRender;
import org.lass.scene.SunflowLog;

/**
 * The executor side of {@code lass spark}: unpacks the scene (once per JVM), renders the task's
 * buckets with the driver's flags and returns their pixels. Errors of the scene or the model
 * come back as a result line, so the driver can name them without a Spark stack trace.
 */
final class RenderTiles implements Function<TileTask, TileResult> {
    private static final long serialVersionUID = 1L;

    private final BucketRender.TaskJob job;
    private final Broadcast<SceneBundle> scene;
    private final Broadcast<ShippedFile> model;
    private final String sharedScene;
    private final String sharedModel;
    private final String driverFolder;
    private final int bucketsX;
    private final int bucketsY;
    private final int verbosity;
    private final BucketRender.Stage stage;
    private final double cutoff;
    private final int frame;
    private final int requestedPatches;
    private final int tracedPatches;
    private final BucketRender.WaveSetting wave;

    RenderTiles(BucketRender.TaskJob job, Broadcast<SceneBundle> scene, Broadcast<ShippedFile> model, String sharedScene,
                String sharedModel, String driverFolder, int bucketsX, int bucketsY, int verbosity,
                BucketRender.Stage stage, double cutoff, int frame, int requestedPatches, int tracedPatches) {
        this(job, scene, model, sharedScene, sharedModel, driverFolder, bucketsX, bucketsY, verbosity, stage, cutoff, null,
            frame, requestedPatches, tracedPatches);
    }

    /** A stage's tasks; {@code wave} is the policy of a wave's ({@link BucketRender.Stage#WAVE}), else null. */
    RenderTiles(BucketRender.TaskJob job, Broadcast<SceneBundle> scene, Broadcast<ShippedFile> model, String sharedScene,
                String sharedModel, String driverFolder, int bucketsX, int bucketsY, int verbosity,
                BucketRender.Stage stage, double cutoff, BucketRender.WaveSetting wave, int frame, int requestedPatches,
                int tracedPatches) {
        this.wave = wave;
        this.frame = frame;
        this.requestedPatches = requestedPatches;
        this.tracedPatches = tracedPatches;
        this.stage = stage;
        this.cutoff = cutoff;
        this.job = job;
        this.scene = scene;
        this.model = model;
        this.sharedScene = sharedScene;
        this.sharedModel = sharedModel;
        this.driverFolder = driverFolder;
        this.bucketsX = bucketsX;
        this.bucketsY = bucketsY;
        this.verbosity = verbosity;
    }

    /**
     * Spark setting for tests only: when true, the first attempt of every task fails (before it
     * renders), so that Spark's retry of a failed task can be tried for real. Nothing else reads it.
     */
    static final String FAIL_FIRST_ATTEMPT = "spark.lass.test.failFirstAttempt";

    @Override
    public TileResult call(TileTask task) {
        TaskContext attempt = TaskContext.get();
        if (attempt != null && attempt.attemptNumber() == 0 && SparkEnv.get() != null
                && SparkEnv.get().conf().getBoolean(FAIL_FIRST_ATTEMPT, false)) {
            // Thrown, not returned as a result line: Spark sees a failed attempt and retries it.
            throw new IllegalStateException("injected failure of task " + task.index() + "'s first attempt ("
                + FAIL_FIRST_ATTEMPT + ")");
        }
        String executorId = SparkEnv.get() == null ? "?" : SparkEnv.get().executorId();
        String host = hostName();
        String executor = executorId + "@" + host;
        Path folder = null;
        try {
            SunflowLog.install().verbosity(Math.min(verbosity, 1));
            long t0 = System.nanoTime();
            Path sceneFile;
            if (scene != null) {
                SceneBundle bundle = scene.value();
                sceneFile = bundle.sceneFile();
                folder = bundle.unpackedFolder();
            } else {
                sceneFile = Path.of(sharedScene);
            }
            Path modelFile = model != null ? model.value().file() : sharedModel == null ? null : Path.of(sharedModel);
            TaskContext context = TaskContext.get();
            int threads = context == null ? 1 : Math.max(1, context.cpus());
            BucketRender render = BucketRender.forTask(job, sceneFile, modelFile, threads, stage, cutoff, wave, frame,
                requestedPatches, tracedPatches);
            TileDisplay display = new TileDisplay();
            BucketRender.RenderedBuckets out = render.render(bucketsX, bucketsY, task.mask(bucketsX * bucketsY), display);
            long renderNanos = out.stats().wallTimeNanos();
            return new TileResult(task.index(), display.tiles(), null, executorId, host, out.counters().samplesTaken,
                TileResult.Rays.of(out.stats()), renderNanos, System.nanoTime() - t0 - renderNanos, out.probes());
        } catch (RuntimeException | LinkageError e) {
            String message = e.getMessage() == null || e.getMessage().isBlank() ? e.toString() : e.getMessage();
            if (folder != null) {
                message = message.replace(folder.toString() + "/", driverFolder + "/").replace(folder.toString(),
                    driverFolder);
            }
            return new TileResult(task.index(), List.of(), "task " + task.index() + " on executor " + executor + ": "
                + message.replaceAll("\\s*[\\r\\n]+\\s*", " ").trim(), executorId, host, 0, TileResult.Rays.NONE, 0, 0,
                null);
        }
    }

    private static String hostName() {
        try {
            return InetAddress.getLocalHost().getHostName();
        } catch (java.io.IOException e) {
            return "?";
        }
    }
}
