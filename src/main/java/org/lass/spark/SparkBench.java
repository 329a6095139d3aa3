package org.lass.spark;

import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.lass.render.ImageSettings;
import org.lass.render.Io;
import org.lass.render.Outputs;
import org.lass.render.RenderJob;
import org.lass.render.RenderResult;
import org.lass.render.SparkResult;
import org.lass.io.AtomicFile;

/**
 * {@code lass bench --spark}: wall time of a plain {@code lass render} against {@code lass spark}
 * on {@code local[1]} and {@code local[2]}, alternated in one JVM after a warm-up of each, medians
 * of the repeats; every Spark image is checked against the plain render's bytes. Spark's start-up
 * is part of a spark run's wall time, as a user pays it.
 */
public final class SparkBench {
    private SparkBench() {
    }

    /** Runs the bench; writes {@code out/README.md} and returns the table. */
    public static String run(Path scene, int width, int height, int aaMin, int aaMax, String filter, int repeats,
                             Path out, PrintStream log) throws IOException {
        Files.createDirectories(out);
        RenderJob common = RenderJob.of(scene).withImage(ImageSettings.SCENE.withResolution(width, height)
            .withAntiAliasing(aaMin, aaMax).withFilter(filter).withVerbosity(0));
        Map<String, String> runs = new LinkedHashMap<>();
        runs.put("render (2 threads)", null);
        runs.put("spark local[1]", "local[1]");
        runs.put("spark local[2]", "local[2]");
        Map<String, double[]> seconds = new LinkedHashMap<>();
        Map<String, String> stages = new LinkedHashMap<>();
        runs.keySet().forEach(k -> seconds.put(k, new double[repeats]));
        byte[] reference = null;
        for (int round = -1; round < repeats; round++) {
            for (Map.Entry<String, String> e : runs.entrySet()) {
                Path image = out.resolve("image-" + e.getKey().replaceAll("[^a-z0-9]+", "_") + ".png");
                RenderJob job = common.withOutputs(Outputs.NONE.withImage(image));
                Io io = new Io(new PrintStream(OutputStream.nullOutputStream(), true, StandardCharsets.UTF_8), log);
                long t0 = System.nanoTime();
                RenderResult spark = null;
                if (e.getValue() == null) {
                    job.withImage(job.image().withThreads(0)).run(io.out(), log);
                } else {
                    List<RenderResult> results = SparkCommand.run(job, e.getValue(), io);
                    if (results.size() != 1 || results.get(0).spark() == null) {
                        throw new IllegalStateException("bench run failed (" + e.getKey() + ")");
                    }
                    spark = results.get(0);
                }
                double s = (System.nanoTime() - t0) / 1e9;
                byte[] bytes = Files.readAllBytes(image);
                if (reference == null) {
                    reference = bytes;
                } else if (!Arrays.equals(reference, bytes)) {
                    throw new IllegalStateException(e.getKey() + " wrote a different image than the plain render");
                }
                log.printf(Locale.ROOT, "[bench] %s %s: %.3f s%n", round < 0 ? "warm-up" : "round " + (round + 1),
                    e.getKey(), s);
                if (round >= 0) {
                    seconds.get(e.getKey())[round] = s;
                    stages.put(e.getKey(), spark == null ? "" : stages(spark.spark()));
                }
            }
        }
        double plain = median(seconds.get("render (2 threads)"));
        StringBuilder md = new StringBuilder();
        md.append(String.format(Locale.ROOT, "%s at %dx%d, aa %d %d, %s filter; %d alternated rounds after a warm-up,"
            + " one JVM; medians.%n%n", scene.getFileName(), width, height, aaMin, aaMax, filter, repeats));
        md.append("| run | median wall s | runs (s) | against render |\n|---|---:|---|---:|\n");
        for (Map.Entry<String, double[]> e : seconds.entrySet()) {
            double m = median(e.getValue());
            md.append(String.format(Locale.ROOT, "| %s | %.2f | %s | %.2fx |%n", e.getKey(), m, join(e.getValue()),
                m / plain));
        }
        md.append("\nStages of the last round (from each spark result):\n\n");
        stages.forEach((k, v) -> {
            if (!v.isEmpty()) {
                md.append("- ").append(k).append(": ").append(v).append('\n');
            }
        });
        md.append("\nEvery image equals the plain render's bytes.\n");
        AtomicFile.writeString(out.resolve("README.md"), md.toString(), "spark bench report");
        return md.toString();
    }

    /** A spark run's tasks and stage times, from its result. */
    private static String stages(SparkResult spark) {
        SparkResult.Tasks tasks = spark.tasks();
        SparkResult.Stages s = spark.stages();
        return String.format(Locale.ROOT, "tasks: %d of %d buckets; checks on the driver %.3f s; spark start-up %.3f s;"
                + " render %.3f s (in tasks: %.3f s loading scenes, %.3f s rendering); assemble and write %.3f s",
            tasks.count(), tasks.buckets(), s.checks(), s.sparkStartup() + s.executors(), s.render(), s.taskLoading(),
            s.taskRendering(), s.assemble());
    }

    private static double median(double[] values) {
        double[] v = values.clone();
        Arrays.sort(v);
        return v.length % 2 == 1 ? v[v.length / 2] : (v[v.length / 2 - 1] + v[v.length / 2]) / 2;
    }

    private static String join(double[] values) {
        StringBuilder b = new StringBuilder();
        for (double v : values) {
            b.append(b.length() == 0 ? "" : ", ").append(String.format(Locale.ROOT, "%.2f", v));
        }
        return b.toString();
    }
}
