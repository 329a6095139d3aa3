package org.lass.spark;

import java.nio.file.Path;
import java.util.List;
import java.util.ArrayList;
import java.util.TreeMap;
import java.util.function.Consumer;

import org.apache.spark.SparkConf;
import org.apache.spark.api.java.JavaSparkContext;
import org.apache.spark.broadcast.Broadcast;
import org.apache.spark.scheduler.SparkListener;
import org.apache.spark.scheduler.SparkListenerTaskEnd;
import org.lass.render.BucketRender;
import org.lass.render.Io;
import org.lass.render.RenderResult;
import org.lass.render.UsageException;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.ImageFile;
import org.lass.sampling.LassSampler;
import org.lass.sampling.QualityTarget;
import org.lass.scene.SceneSettings;
import org.lass.scene.SunflowLog;
import org.sunflow.image.Color;

/**
 * The driver of {@code lass spark}: checks the flags and the scene here, starts Spark, ships the
 * scene folder and the model (broadcasts), runs one task per group of buckets, assembles the
 * returned pixels in a display that writes the image atomically, and gives each frame's typed
 * result (the time of each stage, the executors used, the attempts Spark retried) to be printed.
 */
final class SparkRender {
    private static final String LOG_CONFIG = "org/lass/spark/log4j2-lass.properties";

    private SparkRender() {
    }

    /** A failure of Spark itself (start-up, executors, a lost job): one line for the user. */
    static final class SparkFailure extends RuntimeException {
        private static final long serialVersionUID = 1L;

        SparkFailure(String message, Throwable cause) {
            super(message, cause);
        }
    }

    /**
     * Renders the command's job on Spark and hands each frame's result to {@code printed} as the
     * frame is written (one per frame of {@code -anim}, in order); returns them.
     */
    static List<RenderResult> run(SparkCommand command, Io io, Consumer<RenderResult> printed) {
        List<RenderResult> frameResults = new ArrayList<>();
        quietSparkLogs();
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
            SparkConf conf = conf(command, render);
            String master = conf.get("spark.master");
            JavaSparkContext sc = startSpark(conf, master, command.executorTimeout);
            try {
                ExecutorWatch watch = ExecutorWatch.install(sc.sc(), master, command.executorTimeout);
                if (render.verbosity() >= 3) {
                    sc.setLogLevel(render.verbosity() >= 4 ? "INFO" : "WARN");
                }
                long started = System.nanoTime();
                awaitExecutors(sc, master, Math.max(1, command.executorTimeout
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
                        LearnStage learning = null;
                        long planned = System.nanoTime();
                        SunflowLog.install().taskStart("Rendering", 0, plan.buckets());
                        try {
                            if (!render.learning()) {
                                tasks = TileTask.split(plan.buckets(), tileCount);
                                RenderTiles function = new RenderTiles(render.taskJob(), sceneBroadcast, modelBroadcast,
                                    sceneAbsolute.toString(), sharedModel, sceneAbsolute.getParent().toString(),
                                    plan.bucketsX(), plan.bucketsY(), render.verbosity(), BucketRender.Stage.RENDER, 0,
                                    frame, 0, 0);
                                results.addAll(runStage(sc, tasks, function, 0));
                            } else {
                                tasks = new ArrayList<>();
                                learning = learn(sc, render, plan, sceneBroadcast, sceneAbsolute, tileCount, frame,
                                    tasks, results);
                            }
                        } finally {
                            SunflowLog.install().taskStop();
                        }
                        long rendered = System.nanoTime();
                        assemble(results, plan.settings(), output);
                        output.commit();
                        if (learning != null && render.saveModelTarget() != null && learning.model() != null) {
                            saveModel(learning.model(), render.saveModelTarget());
                        }
                        long written = System.nanoTime();
                        long[] t = i == 0 ? new long[] {start, checked, started, executorsUp, rendered, written}
                            : new long[] {frameStart, planned, planned, planned, rendered, written};
                        List<RenderResult.FailedAttempt> failed = watch.failedAttempts();
                        List<RenderResult.FailedAttempt> retried = failed.subList(failedBefore, failed.size());
                        RenderResult result = result(render, plan, master, tasks, results, bundle, model, t,
                            learning == null ? null : learning.report(),
                            retried, render.output(frame));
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

    /** {@code --save-model}: the learned model's file, copied atomically into place. */
    private static void saveModel(Path learned, Path target) {
        try {
            byte[] bytes = java.nio.file.Files.readAllBytes(learned);
            org.lass.io.AtomicFile.write(target, "model", out -> out.write(bytes));
        } catch (java.io.IOException e) {
            throw new SparkFailure("cannot write " + target + ": " + e.getMessage(), e);
        }
    }

    /** Runs one job of tasks; a task's own error (scene, model) ends the render with that line. */
    private static List<TileResult> runStage(JavaSparkContext sc, List<TileTask> tasks, RenderTiles function,
                                             int bucketsBefore) {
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
            throw new SparkFailure("the Spark job failed: " + sparkMessage(e), e);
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

    /**
     * {@code --learn}: the driver learns as the local render does (its patches at full depth, the
     * probe, training and the quality match, with no bucket), ships the model, and one stage renders
     * every bucket with it (or with Sunflow's rule when the learning fell back); each task traces the
     * driver's patches that lie in its buckets again, so the image equals the local render's. A
     * render to a quality ({@code --quality}) runs a stage per wave instead ({@link #waves}).
     */
    private static LearnStage learn(JavaSparkContext sc, BucketRender render, BucketRender.Plan plan,
                                    Broadcast<SceneBundle> sceneBroadcast, Path sceneAbsolute, int tileCount, int frame,
                                    List<TileTask> tasks, List<TileResult> results) {
        try {
            Path modelFile;
            BucketRender.Learned learned;
            try {
                Path folder = java.nio.file.Files.createTempDirectory("lass-learned-");
                folder.toFile().deleteOnExit();
                modelFile = folder.resolve("learned.model");
                learned = render.learnOnDriver(modelFile, plan.bucketsX(), plan.bucketsY());
                modelFile.toFile().deleteOnExit();
            } catch (java.io.IOException e) {
                throw new SparkFailure("cannot write the learned model: " + e.getMessage(), e);
            }
            long t0 = System.nanoTime();
            Broadcast<ShippedFile> learnedModel = learned.rule() ? null : sc.broadcast(ShippedFile.of(modelFile));
            String dir = sceneAbsolute.getParent().toString();
            List<RenderResult.Wave> waves = List.of();
            RenderResult.Quality quality = null;
            if (render.quality()) {
                waves = waves(sc, render, plan, sceneBroadcast, learnedModel, sceneAbsolute, tileCount, frame, learned,
                    tasks, results);
                quality = render.qualityResult();
            } else {
                List<TileTask> split = TileTask.split(plan.buckets(), tileCount);
                RenderTiles buckets = new RenderTiles(render.taskJob(), sceneBroadcast, learnedModel,
                    sceneAbsolute.toString(), null, dir, plan.bucketsX(), plan.bucketsY(), render.verbosity(),
                    BucketRender.Stage.LEARNED, learned.cutoff(), frame, learned.requestedPatches(),
                    learned.tracedPatches());
                results.addAll(runStage(sc, split, buckets, 0));
                tasks.addAll(split);
            }
            long t1 = System.nanoTime();
            RenderResult.DriverLearning report = new RenderResult.DriverLearning(learned.seconds(),
                learned.tracedPatches(), learned.outcome(), learned.classifier(), learned.cutoff(), plan.buckets(),
                tasks.size(), (t1 - t0) / 1e9, waves, quality);
            // A model that lost its match is still written (with its cutoff), as the local render saves it.
            return new LearnStage(java.nio.file.Files.isRegularFile(modelFile) ? modelFile : null, report);
        } finally {
            render.finishDriver();
        }
    }

    /**
     * A render to a quality's buckets, one stage per wave: before each, the driver's wave control (the
     * learning's own) sets the wave's policy from the probes of the buckets of the waves before it;
     * the wave's tasks render its buckets with that policy, probing, and send back each bucket's
     * probes, which the driver takes before the next wave is set. A task's result depends on its
     * buckets and the wave's policy alone, so a retried task returns the same; the probes' totals sum
     * in bucket order whatever order the tasks return in, so every wave gets the local render's policy.
     */
    private static List<RenderResult.Wave> waves(JavaSparkContext sc, BucketRender render, BucketRender.Plan plan,
                                                 Broadcast<SceneBundle> sceneBroadcast,
                                                 Broadcast<ShippedFile> learnedModel, Path sceneAbsolute,
                                                 int tileCount, int frame, BucketRender.Learned learned,
                                                 List<TileTask> tasks, List<TileResult> results) {
        List<RenderResult.Wave> waves = new ArrayList<>();
        int[][] buckets = render.waves();
        // The waves' buckets are dealt to tasks by position: a task's result depends on them and the wave's policy alone.
        int done = 0;
        for (int w = 0; w < buckets.length; w++) {
            if (buckets[w].length == 0) {
                continue; // as the local render, which asks its control only for waves with buckets
            }
            long w0 = System.nanoTime();
            BucketRender.WaveSetting policy = render.wavePolicy(w);
            if (policy.kind() == QualityTarget.Kind.LEARNED && learnedModel == null) {
                throw new IllegalStateException("wave " + (w + 1) + " renders with a model the driver did not ship");
            }
            List<TileTask> split = TileTask.split(buckets[w], tileCount);
            RenderTiles function = new RenderTiles(render.taskJob(), sceneBroadcast,
                policy.kind() == QualityTarget.Kind.LEARNED ? learnedModel : null,
                sceneAbsolute.toString(), null, sceneAbsolute.getParent().toString(), plan.bucketsX(), plan.bucketsY(),
                render.verbosity(), BucketRender.Stage.WAVE, Double.NaN, policy, frame, learned.requestedPatches(),
                learned.tracedPatches());
            List<TileResult> wave = runStage(sc, split, function, done);
            for (TileResult r : wave) {
                render.addProbes(r.probes());
            }
            results.addAll(wave);
            tasks.addAll(split);
            done += buckets[w].length;
            if (!render.inWaves()) {
                break; // one stage of every bucket at full depth: no wave to report
            }
            waves.add(new RenderResult.Wave(w + 1, policy.describe(render.contrast()), buckets[w].length, split.size(),
                (System.nanoTime() - w0) / 1e9));
        }
        return waves;
    }

    /** What {@link #learn} did: the learned model's file (null when none was written) and its figures. */
    private record LearnStage(Path model, RenderResult.DriverLearning report) {
    }

    private static void quietSparkLogs() {
        if (System.getProperty("log4j2.configurationFile") == null) {
            System.setProperty("log4j2.configurationFile", "classpath:" + LOG_CONFIG);
        }
    }

    private static SparkConf conf(SparkCommand command, BucketRender render) {
        SparkConf conf = new SparkConf();
        for (String setting : command.conf) {
            int eq = setting.indexOf('=');
            conf.set(setting.substring(0, eq), setting.substring(eq + 1));
        }
        String master = command.master != null ? command.master : conf.get("spark.master", "local[*]");
        conf.setMaster(master);
        conf.setIfMissing("spark.app.name", "lass spark " + render.scene().getFileName());
        conf.setIfMissing("spark.ui.enabled", "false");
        conf.setIfMissing("spark.ui.showConsoleProgress", "false");
        String opens = conf.get("spark.executor.extraJavaOptions", "");
        if (!opens.contains("--add-opens=java.base/sun.nio.ch")) {
            conf.set("spark.executor.extraJavaOptions", (opens + " " + JavaOpens.flags()).trim());
        }
        String jars = System.getProperty("lass.spark.jars");
        if (!master.startsWith("local") && !conf.contains("spark.jars") && jars != null && !jars.isBlank()) {
            conf.set("spark.jars", String.join(",", jars.split(java.io.File.pathSeparator)));
        }
        return conf;
    }

    /**
     * Starts Spark. On a cluster master the start itself waits for the master to register the
     * application (Spark gives up only after a minute), so it runs in a thread of its own and is
     * given up after {@code timeoutSeconds}; a context that completes after that is stopped.
     */
    private static JavaSparkContext startSpark(SparkConf conf, String master, int timeoutSeconds) {
        if (master.startsWith("local")) {
            return construct(conf, master);
        }
        java.util.concurrent.CompletableFuture<JavaSparkContext> start = new java.util.concurrent.CompletableFuture<>();
        Thread thread = new Thread(() -> {
            try {
                start.complete(construct(conf, master));
            } catch (RuntimeException e) {
                start.completeExceptionally(e);
            }
        }, "lass-spark-start");
        thread.setDaemon(true);
        thread.start();
        try {
            return start.get(timeoutSeconds, java.util.concurrent.TimeUnit.SECONDS);
        } catch (java.util.concurrent.TimeoutException e) {
            start.thenAccept(JavaSparkContext::stop);
            throw new SparkFailure("no Spark master at " + master + " registered the job within " + timeoutSeconds
                + " s (is the master up and reachable? see --executor-timeout)", null);
        } catch (java.util.concurrent.ExecutionException e) {
            throw (RuntimeException) e.getCause();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new SparkFailure("interrupted while starting Spark", e);
        }
    }

    private static JavaSparkContext construct(SparkConf conf, String master) {
        try {
            return new JavaSparkContext(conf);
        } catch (Exception | ExceptionInInitializerError e) { // Scala throws SparkException unchecked
            String message = sparkMessage(e);
            if (message.contains("Master URL")) {
                throw new UsageException("unknown Spark master URL '" + master + "' (expected local[N], local[*],"
                    + " spark://HOST:PORT, yarn or k8s://HOST:PORT): " + message);
            }
            throw new SparkFailure("cannot start Spark with master " + master + ": " + message, e);
        }
    }

    /** On a cluster master: waits until an executor has registered, or fails after the timeout. */
    private static void awaitExecutors(JavaSparkContext sc, String master, int timeoutSeconds) {
        if (master.startsWith("local")) {
            return;
        }
        long deadline = System.nanoTime() + timeoutSeconds * 1_000_000_000L;
        while (System.nanoTime() < deadline) {
            if (sc.sc().isStopped()) {
                throw new SparkFailure("Spark stopped while waiting for executors at " + master
                    + " (is the master reachable?)", null);
            }
            if (sc.sc().statusTracker().getExecutorInfos().length > 1) {
                return;
            }
            try {
                Thread.sleep(100);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new SparkFailure("interrupted while waiting for executors", e);
            }
        }
        throw new SparkFailure("no Spark executor registered with " + master + " within " + timeoutSeconds
            + " s (is the master up, with a worker that has free cores and memory? see --executor-timeout)", null);
    }

    /** The innermost useful line of a Spark exception: the cause's message, without Spark's stage prefix. */
    static String sparkMessage(Throwable e) {
        Throwable deepest = e;
        while (deepest.getCause() != null && deepest.getCause() != deepest) {
            deepest = deepest.getCause();
        }
        String message = deepest.getMessage() != null && !deepest.getMessage().isBlank() ? deepest.getMessage()
            : e.getMessage() != null ? e.getMessage() : e.toString();
        String line = message.split("\\R", 2)[0].trim();
        return line.replaceFirst("^Job aborted due to stage failure: ", "");
    }

    /** Replays the tasks' buckets into a display that writes the image; every pixel must arrive once. */
    private static void assemble(List<TileResult> results, SceneSettings s, ImageFile output) {
        CapturingDisplay display = new CapturingDisplay(output.display());
        display.imageBegin(s.width(), s.height(), s.bucketSize());
        boolean[] covered = new boolean[s.width() * s.height()];
        long pixels = 0;
        for (TileResult result : results) {
            for (Tile t : result.tiles()) {
                Color[] colours = new Color[t.width() * t.height()];
                for (int i = 0; i < colours.length; i++) {
                    colours[i] = new Color(t.rgb()[3 * i], t.rgb()[3 * i + 1], t.rgb()[3 * i + 2]);
                }
                for (int y = 0; y < t.height(); y++) {
                    for (int x = 0; x < t.width(); x++) {
                        int p = t.x() + x + (t.y() + y) * s.width();
                        if (covered[p]) {
                            throw new SparkFailure("pixel " + (t.x() + x) + "," + (t.y() + y) + " came back twice", null);
                        }
                        covered[p] = true;
                        pixels++;
                    }
                }
                display.imagePrepare(t.x(), t.y(), t.width(), t.height(), result.task());
                display.imageUpdate(t.x(), t.y(), t.width(), t.height(), colours, t.alpha());
            }
        }
        if (pixels != covered.length) {
            throw new SparkFailure("the tasks returned " + pixels + " of " + covered.length + " pixels", null);
        }
        display.imageEnd();
    }

    /**
     * The frame's typed result: the image, its rays and what Spark did. {@code t} holds the frame's
     * instants: start, checked, Spark started, executors up, rendered, written.
     */
    private static RenderResult result(BucketRender render, BucketRender.Plan plan, String master,
                                       List<TileTask> tasks, List<TileResult> results, SceneBundle bundle,
                                       ShippedFile model, long[] t, RenderResult.DriverLearning learning,
                                       List<RenderResult.FailedAttempt> failed, Path output) {
        SceneSettings s = plan.settings();
        double pixels = (double) s.width() * s.height();
        TileResult.Rays rays = TileResult.Rays.NONE;
        long renderNanos = 0;
        long loadNanos = 0;
        TreeMap<String, RenderResult.Executor> executors = new TreeMap<>();
        for (TileResult r : results) {
            rays = rays.plus(r.rays());
            renderNanos += r.renderNanos();
            loadNanos += r.loadNanos();
            RenderResult.Executor executor = new RenderResult.Executor(r.executorId(), r.host());
            executors.put(executor.name(), executor);
        }
        RenderResult.Shipped shipped = bundle == null ? null : new RenderResult.Shipped(bundle.files(), bundle.size(),
            model == null ? null : model.size());
        RenderResult.Stages stages = new RenderResult.Stages(seconds(t[1] - t[0]), seconds(t[2] - t[1]),
            seconds(t[3] - t[2]), seconds(t[4] - t[3]), loadNanos / 1e9, renderNanos / 1e9, seconds(t[5] - t[4]));
        RenderResult.Spark spark = new RenderResult.Spark(master, plan.policy(), List.copyOf(executors.values()),
            new RenderResult.Tasks(tasks.size(), plan.buckets(), plan.bucketsX(), plan.bucketsY(), s.bucketSize()),
            shipped, stages, learning, failed.size(), failed.isEmpty() ? null : failed.get(0));
        RenderResult.Samples samples = new RenderResult.Samples(rays.eye() / pixels, rays.eye(), rays.shadow(),
            rays.reflection(), rays.glossy(), rays.refraction(), rays.total());
        return new RenderResult(null, render.scene().toString(), s.width(), s.height(), LassSampler.NAME, s.aaMin(),
            s.aaMax(), s.filter(), samples, t[5] - t[0], null, null, RenderResult.Files.NONE.withImage(output.toString()),
            spark);
    }

    private static double seconds(long nanos) {
        return nanos / 1e9;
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
