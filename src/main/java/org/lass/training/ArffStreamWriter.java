package org.lass.training;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.GZIPOutputStream;
import org.lass.features.FeatureSchema;
import org.lass.model.ArffInfo;
import org.lass.io.AtomicFile;
import org.lass.model.ModelInfo;
import org.lass.model.ModelTarget;
import org.lass.model.WekaSchema;

/**
 * Streams training instances to an ARFF file as they are made, never holding them in memory.
 * The header comes from the {@link FeatureSchema}; a path ending in {@code .gz} is gzip-compressed.
 * The file appears only on a successful {@link #close()} (written to a temp file in the same
 * folder, then renamed); {@link #abort()} or a failure deletes the temp file.
 *
 * <p>The target ({@link ModelTarget}) is the nominal class {@code refine {no,yes}} or the node's
 * numeric label score {@code label_score} (for regression models; "refine" is then "score above
 * the label threshold"). Either way the file is a plain ARFF the Weka Explorer reads.
 *
 * <p>Numbers are written with {@link Double#toString} (integral values without ".0"), which Weka
 * reads back to the same double, so the trainer sees exactly the values the sampler will query
 * with. Not thread-safe: write from one thread (the sampler orders buckets before writing).
 */
public final class ArffStreamWriter implements AutoCloseable {
    private final Path target;
    private final AtomicFile file;
    private final FeatureSchema schema;
    private final ModelTarget modelTarget;
    private final Writer out;
    private final StringBuilder line = new StringBuilder(256);
    private long countNo;
    private long countYes;
    private boolean finished;

    /** Opens {@code target} for the schema's instances, with no metadata comment. */
    public ArffStreamWriter(Path target, FeatureSchema schema) throws IOException {
        this(target, schema, null);
    }

    /**
     * Opens {@code target}; {@code info} (may be {@code null}) is written as a {@code % lass-info}
     * comment so the trainer knows depth, threshold, label kind and scene.
     *
     * @throws IOException naming the path when the folder is missing or not writable
     */
    public ArffStreamWriter(Path target, FeatureSchema schema, ModelInfo info) throws IOException {
        this(target, schema, info, ModelTarget.CLASS);
    }

    /**
     * Opens {@code target} for instances whose target is {@code modelTarget}: the class
     * ({@link ModelTarget#CLASS}, as the other constructors) or the label score
     * ({@link ModelTarget#SCORE}). {@code info} (may be {@code null}) is written as a
     * {@code % lass-info} comment with the target; the trainer needs its threshold for score ARFFs.
     *
     * @throws IOException naming the path when the folder is missing or not writable
     */
    public ArffStreamWriter(Path target, FeatureSchema schema, ModelInfo info, ModelTarget modelTarget) throws IOException {
        if (modelTarget == null) {
            throw new IllegalArgumentException("the ARFF target must be class or score");
        }
        if (info != null && info.labels().target() != null && info.labels().target() != modelTarget) {
            throw new IllegalArgumentException("metadata says target " + info.labels().target().id()
                + ", writer was asked for " + modelTarget.id());
        }
        this.target = target;
        this.schema = schema;
        this.modelTarget = modelTarget;
        this.file = AtomicFile.beside(target, "ARFF");
        Writer w = null;
        try {
            OutputStream stream = Files.newOutputStream(file.temp());
            if (target.getFileName().toString().endsWith(".gz")) {
                stream = new GZIPOutputStream(stream, 1 << 16);
            }
            w = new BufferedWriter(new OutputStreamWriter(stream, StandardCharsets.UTF_8), 1 << 16);
            writeHeader(w, info);
        } catch (IOException | RuntimeException e) {
            if (w != null) {
                try {
                    w.close();
                } catch (IOException ignored) {
                    // already failing
                }
            }
            file.close();
            throw e;
        }
        this.out = w;
    }

    private void writeHeader(Writer w, ModelInfo info) throws IOException {
        w.write("% lass training instances: one line per sample-grid node of a full-depth render\n");
        if (info != null) {
            w.write(ArffInfo.commentLine(info.toBuilder().featureSet(schema.featureSet()).target(modelTarget).build()));
            w.write('\n');
        }
        w.write("@relation " + schema.relationName() + "\n\n");
        for (String name : schema.names()) {
            w.write("@attribute " + name + " numeric\n");
        }
        if (modelTarget == ModelTarget.SCORE) {
            w.write("@attribute " + WekaSchema.SCORE_NAME + " numeric\n\n");
        } else {
            w.write("@attribute " + FeatureSchema.CLASS_NAME + " {" + FeatureSchema.CLASS_NO + "," + FeatureSchema.CLASS_YES + "}\n\n");
        }
        w.write("@data\n");
    }

    /**
     * Appends one instance from a sampler's {@link org.lass.sampling.InstanceSink} call: a class
     * ARFF writes {@code refine}, a score ARFF writes {@code score} (and counts {@code refine}).
     *
     * @throws IllegalArgumentException for a wrong length, a non-finite feature (naming it), or a
     *     score that is negative or not finite in a score ARFF
     */
    public void write(double[] features, double score, boolean refine) throws IOException {
        if (modelTarget == ModelTarget.SCORE && !(score >= 0 && score < Double.POSITIVE_INFINITY)) {
            throw new IllegalArgumentException("label score is " + score + " (must be finite and at least 0)");
        }
        append(features, score, refine);
    }

    /**
     * Appends one instance of a class ARFF.
     *
     * @param features the node's features, {@code schema.size()} finite values
     * @param refine its label
     * @throws IllegalArgumentException for a wrong length or a non-finite value (naming the feature)
     * @throws IllegalStateException for a score ARFF (it needs the score)
     */
    public void write(double[] features, boolean refine) throws IOException {
        if (modelTarget == ModelTarget.SCORE) {
            throw new IllegalStateException("ARFF " + target + " has the label score as its target: write(features, score, refine)");
        }
        append(features, Double.NaN, refine);
    }

    /** What this writer's instances predict. */
    public ModelTarget modelTarget() {
        return modelTarget;
    }

    private void append(double[] features, double score, boolean refine) throws IOException {
        if (finished) {
            throw new IllegalStateException("ARFF writer for " + target + " is closed");
        }
        if (features.length != schema.size()) {
            throw new IllegalArgumentException("expected " + schema.size() + " features, got " + features.length);
        }
        line.setLength(0);
        for (int i = 0; i < features.length; i++) {
            double v = features[i];
            if (!Double.isFinite(v)) {
                throw new IllegalArgumentException("feature " + schema.names().get(i) + " is " + v + " (must be finite)");
            }
            appendNumber(line, v);
            line.append(',');
        }
        if (modelTarget == ModelTarget.SCORE) {
            appendNumber(line, score);
        } else {
            line.append(refine ? FeatureSchema.CLASS_YES : FeatureSchema.CLASS_NO);
        }
        line.append('\n');
        try {
            out.append(line);
        } catch (IOException e) {
            abort();
            throw new IOException("cannot write ARFF " + target + ": " + e.getMessage(), e);
        }
        if (refine) {
            countYes++;
        } else {
            countNo++;
        }
    }

    /** Shortest text that Weka parses back to the same double; integers without a fraction. */
    static void appendNumber(StringBuilder b, double v) {
        if (v == Math.rint(v) && Math.abs(v) < 1e15) {
            b.append((long) v);
        } else {
            b.append(Double.toString(v));
        }
    }

    public long countNo() {
        return countNo;
    }

    public long countYes() {
        return countYes;
    }

    public long count() {
        return countNo + countYes;
    }

    public Path target() {
        return target;
    }

    /** Flushes and renames the temp file onto the target. Calling it again does nothing. */
    @Override
    public void close() throws IOException {
        if (finished) {
            return;
        }
        finished = true;
        try {
            out.close();
            file.commit();
        } catch (IOException e) {
            file.close();
            throw new IOException("cannot write ARFF " + target + ": " + e.getMessage(), e);
        }
    }

    /** Discards everything written: the temp file is deleted and the target is left untouched. */
    public void abort() {
        if (finished) {
            return;
        }
        finished = true;
        try {
            out.close();
        } catch (IOException ignored) {
            // the file is being discarded
        }
        file.close();
    }
}
