package org.lass.spark;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.apache.spark.api.java.JavaSparkContext;
import org.apache.spark.broadcast.Broadcast;
import org.lass.learning.QualityTarget;
import org.lass.render.BucketRender;
import org.lass.render.RenderResult;
import org.lass.render.SparkResult;
import org.lass.sampling.WavePolicy;

/**
 * The stages of a learning render ({@code --learn}): the driver learns, ships the model, and one
 * stage renders every bucket with it; to a quality ({@code --quality}), one stage per wave. Also
 * {@code --save-model}'s copy of the learned model.
 */
final class LearnStages {
    private LearnStages() {
    }

    /** What {@link #learn} did: the learned model's file (null when none was written) and its figures. */
    record Outcome(Path model, SparkResult.DriverLearning report) {
    }

    /** {@code --save-model}: the learned model's file, copied atomically into place. */
    static void saveModel(Path learned, Path target) {
        try {
            byte[] bytes = java.nio.file.Files.readAllBytes(learned);
            org.lass.io.AtomicFile.write(target, "model", out -> out.write(bytes));
        } catch (java.io.IOException e) {
            throw new SparkFailure("cannot write " + target + ": " + e.getMessage(), e);
        }
    }

    /**
     * {@code --learn}: the driver learns as the local render does (its patches at full depth, the
     * probe, training and the quality match, with no bucket), ships the model, and one stage renders
     * every bucket with it (or with Sunflow's rule when the learning fell back); each task traces the
     * driver's patches that lie in its buckets again, so the image equals the local render's. A
     * render to a quality ({@code --quality}) runs a stage per wave instead ({@link #waves}).
     */
    static Outcome learn(JavaSparkContext sc, BucketRender render, BucketRender.Plan plan,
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
            List<SparkResult.Wave> waves = List.of();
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
                results.addAll(SparkStage.run(sc, split, buckets, 0));
                tasks.addAll(split);
            }
            long t1 = System.nanoTime();
            SparkResult.DriverLearning report = new SparkResult.DriverLearning(learned.seconds(),
                learned.tracedPatches(), learned.outcome(), learned.classifier(), learned.cutoff(), plan.buckets(),
                tasks.size(), (t1 - t0) / 1e9, waves, quality);
            // A model that lost its match is still written (with its cutoff), as the local render saves it.
            return new Outcome(java.nio.file.Files.isRegularFile(modelFile) ? modelFile : null, report);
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
    private static List<SparkResult.Wave> waves(JavaSparkContext sc, BucketRender render, BucketRender.Plan plan,
                                                 Broadcast<SceneBundle> sceneBroadcast,
                                                 Broadcast<ShippedFile> learnedModel, Path sceneAbsolute,
                                                 int tileCount, int frame, BucketRender.Learned learned,
                                                 List<TileTask> tasks, List<TileResult> results) {
        List<SparkResult.Wave> waves = new ArrayList<>();
        int[][] buckets = render.waves();
        // The waves' buckets are dealt to tasks by position: a task's result depends on them and the wave's policy alone.
        int done = 0;
        for (int w = 0; w < buckets.length; w++) {
            if (buckets[w].length == 0) {
                continue; // as the local render, which asks its control only for waves with buckets
            }
            long w0 = System.nanoTime();
            BucketRender.WaveSetting policy = render.wavePolicy(w);
            if (policy.kind() == WavePolicy.Kind.LEARNED && learnedModel == null) {
                throw new IllegalStateException("wave " + (w + 1) + " renders with a model the driver did not ship");
            }
            List<TileTask> split = TileTask.split(buckets[w], tileCount);
            RenderTiles function = new RenderTiles(render.taskJob(), sceneBroadcast,
                policy.kind() == WavePolicy.Kind.LEARNED ? learnedModel : null,
                sceneAbsolute.toString(), null, sceneAbsolute.getParent().toString(), plan.bucketsX(), plan.bucketsY(),
                render.verbosity(), BucketRender.Stage.WAVE, Double.NaN, policy, frame, learned.requestedPatches(),
                learned.tracedPatches());
            List<TileResult> wave = SparkStage.run(sc, split, function, done);
            for (TileResult r : wave) {
                render.addProbes(r.probes());
            }
            results.addAll(wave);
            tasks.addAll(split);
            done += buckets[w].length;
            if (!render.inWaves()) {
                break; // one stage of every bucket at full depth: no wave to report
            }
            waves.add(new SparkResult.Wave(w + 1, policy.describe(render.contrast()), buckets[w].length, split.size(),
                (System.nanoTime() - w0) / 1e9));
        }
        return waves;
    }
}
