package org.lass.render;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;

import org.lass.features.FeatureSchema;
import org.lass.features.LabelRule;
import org.lass.io.AtomicFile;
import org.lass.io.JsonText;
import org.lass.learning.TrainingObserver;
import org.lass.model.ModelInfo;
import org.lass.model.ModelTarget;
import org.lass.scene.RenderStats;
import org.lass.training.ArffStreamWriter;
import org.lass.training.Trainer;
import org.lass.training.TrainerOptions;
import org.lass.training.TrainingResult;

/**
 * The training part of a {@code --train} render: one instance per node streamed into an ARFF
 * while the render runs ({@link #observer}), then training from it, its report with the render's
 * dump figures, and the temporary ARFF removed. What the result shows of it is only the counts,
 * {@link RenderResult.DumpedInstances} ({@link #figures}).
 */
final class TrainingDump {
    private final Path model;
    private final Path arffPath;
    private final boolean temporaryArff;
    private final ArffStreamWriter arffWriter;
    private final TrainingObserver trainingObserver;

    private TrainingDump(Path model, Path arffPath, boolean temporaryArff, ArffStreamWriter arffWriter,
                         TrainingObserver trainingObserver) {
        this.model = model;
        this.arffPath = arffPath;
        this.temporaryArff = temporaryArff;
        this.arffWriter = arffWriter;
        this.trainingObserver = trainingObserver;
    }

    /** Opens the ARFF ({@code arff}, or a temporary file beside {@code model}) for the render's nodes. */
    static TrainingDump open(Path model, Path arff, FeatureSchema schema, ModelInfo info, ModelTarget target,
                             LabelRule rule) throws IOException {
        Path arffPath;
        boolean temporary = false;
        if (arff != null) {
            arffPath = arff;
        } else {
            Path dir = model.toAbsolutePath().getParent();
            arffPath = Files.createTempFile(dir, "." + model.getFileName() + ".", ".arff.gz");
            Files.delete(arffPath);
            temporary = true;
        }
        ArffStreamWriter writer = new ArffStreamWriter(arffPath, schema, info, target);
        return new TrainingDump(model, arffPath, temporary, writer, new TrainingObserver(schema, rule, writer::write));
    }

    /** What the render's session reports its nodes to. */
    TrainingObserver observer() {
        return trainingObserver;
    }

    /** The instances written so far, as the result shows them. */
    RenderResult.DumpedInstances figures() {
        return new RenderResult.DumpedInstances(trainingObserver.instances(), trainingObserver.positives(),
            trainingObserver.nonFiniteCorners());
    }

    /** The files training wrote: the model, its report, and the ARFF when it is kept (else null). */
    record Trained(String model, String report, String arff) {
    }

    /** After the render: closes the ARFF, trains, prints the report to {@code err}. */
    Trained train(TrainerOptions options, RenderStats stats, String settingsText, PrintStream err) throws IOException {
        arffWriter.close();
        try {
            TrainingResult result = Trainer.trainFromArff(arffPath, model, options, null);
            addDumpFigures(Path.of(result.report().reportPath()), stats, settingsText);
            err.print(result.report().toText());
            err.printf(Locale.ROOT, "Dump           %d instances in %.1f s of full-depth rendering (%.0f instances/s)%n",
                trainingObserver.instances(), stats.wallTimeSeconds(),
                trainingObserver.instances() / Math.max(1e-9, stats.wallTimeSeconds()));
            return new Trained(model.toString(), result.report().reportPath(), temporaryArff ? null : arffPath.toString());
        } finally {
            if (temporaryArff) {
                Files.deleteIfExists(arffPath);
            }
        }
    }

    /** The render failed or was cancelled: removes the half-written ARFF. */
    void abort() {
        arffWriter.abort();
    }

    /** Adds the training render's figures (time to dump the instances) to the JSON report. */
    private void addDumpFigures(Path report, RenderStats stats, String settingsText) throws IOException {
        Map<String, Object> json = JsonText.readObject(Files.readString(report));
        Map<String, Object> dump = new LinkedHashMap<>();
        dump.put("scene", settingsText);
        dump.put("renderMillis", stats.wallTimeNanos() / 1_000_000);
        dump.put("instances", trainingObserver.instances());
        dump.put("refine", trainingObserver.positives());
        dump.put("instancesPerSecond", trainingObserver.instances() / Math.max(1e-9, stats.wallTimeSeconds()));
        dump.put("nonFiniteCorners", trainingObserver.nonFiniteCorners());
        long[] perLevel = trainingObserver.instancesPerLevel();
        Map<String, Object> levels = new LinkedHashMap<>();
        for (int level = 0; level < perLevel.length; level++) {
            if (perLevel[level] > 0) {
                levels.put(Integer.toString(level), perLevel[level]);
            }
        }
        dump.put("instancesPerLevel", levels);
        json.put("dump", dump);
        AtomicFile.writeString(report, JsonText.write(json) + "\n", "training report");
    }
}
