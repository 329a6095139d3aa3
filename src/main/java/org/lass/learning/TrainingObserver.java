package org.lass.learning;

import java.io.IOException;
import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;
import org.lass.features.FeatureExtractor;
import org.lass.features.FeatureSchema;
import org.lass.features.LabelRule;
import org.lass.features.NodeLabel;
import org.lass.grid.Node;
import org.lass.grid.SampleGrid;
import org.lass.sampling.BucketGeometry;
import org.lass.sampling.BucketObserver;
import org.lass.sampling.InstanceSink;
import org.lass.sampling.SamplerSettings;

/**
 * The training sampler's instance writer: after each bucket of a full-depth render (or learning
 * patch), visits every node of its window the refiner decided on (all levels above the finest), computes its features from its corners
 * and its label from its full-depth samples, and streams them to an {@link InstanceSink}. Buckets
 * are emitted in bucket-order sequence, whatever thread finished first, so the stream does not
 * depend on the thread count; only buckets that finished early wait in memory.
 */
public final class TrainingObserver implements BucketObserver {
    private final FeatureSchema schema;
    private final LabelRule rule;
    private final InstanceSink sink;
    private final ThreadLocal<FeatureExtractor> extractors;
    private final Map<Integer, double[]> waiting = new HashMap<>();
    private int nextSequence;
    private long instances;
    private long positives;
    private long nonFiniteCorners;
    private final long[] instancesPerLevel = new long[16];

    public TrainingObserver(FeatureSchema schema, LabelRule rule, InstanceSink sink) {
        this.schema = schema;
        this.rule = rule;
        this.sink = sink;
        this.extractors = ThreadLocal.withInitial(() -> new FeatureExtractor(schema));
    }

    @Override
    public void bucketDone(int sequence, BucketGeometry bucket, SampleGrid grid) throws IOException {
        SamplerSettings s = bucket.settings();
        int unsampled = bucket.firstUnsampledInWindow(grid);
        if (unsampled >= 0) {
            throw new IllegalStateException("training needs a full-depth render: grid point " + unsampled
                + " was not sampled");
        }
        int width = schema.size() + 1;
        Rows rows = new Rows(width);
        Node node = new Node();
        double[] features = new double[schema.size()];
        FeatureExtractor extractor = extractors.get();
        int[] nonFinite = {0};
        for (int x = bucket.windowX0(); x < bucket.windowX1(); x += s.maxStep) {
            for (int y = bucket.windowY0(); y < bucket.windowY1(); y += s.maxStep) {
                visit(s, grid, node, x, y, s.maxStep, s.topThreshold, extractor, features, rows, nonFinite);
            }
        }
        flush(sequence, rows.trimmed(), nonFinite[0]);
    }

    private void visit(SamplerSettings s, SampleGrid grid, Node node, int x, int y, int step, float contrast,
                       FeatureExtractor extractor, double[] features, Rows rows, int[] nonFinite) {
        if (step <= s.minStep) {
            return;
        }
        node.set(grid, x, y, step, s.levelOf(step), contrast).topStep(s.maxStep);
        nonFinite[0] += extractor.extract(node, features);
        double score = NodeLabel.score(rule.kind(), node);
        rows.add(features, score);
        int half = step >> 1;
        visit(s, grid, node, x, y, half, contrast * 2, extractor, features, rows, nonFinite);
        visit(s, grid, node, x + half, y, half, contrast * 2, extractor, features, rows, nonFinite);
        visit(s, grid, node, x, y + half, half, contrast * 2, extractor, features, rows, nonFinite);
        visit(s, grid, node, x + half, y + half, half, contrast * 2, extractor, features, rows, nonFinite);
    }

    private synchronized void flush(int sequence, double[] rows, int nonFinite) throws IOException {
        nonFiniteCorners += nonFinite;
        waiting.put(sequence, rows);
        double[] next;
        while ((next = waiting.remove(nextSequence)) != null) {
            write(next);
            nextSequence++;
        }
    }

    private void write(double[] rows) throws IOException {
        int width = schema.size() + 1;
        double[] features = new double[schema.size()];
        for (int at = 0; at + width <= rows.length; at += width) {
            System.arraycopy(rows, at, features, 0, schema.size());
            double score = rows[at + schema.size()];
            boolean refine = rule.refine(score, (int) features[0]);
            sink.accept(features, score, refine);
            instances++;
            if (refine) {
                positives++;
            }
            int level = (int) features[0];
            if (level >= 0 && level < instancesPerLevel.length) {
                instancesPerLevel[level]++;
            }
        }
    }

    /** Instances written so far. */
    public synchronized long instances() {
        return instances;
    }

    public synchronized long positives() {
        return positives;
    }

    /** Corner samples with NaN or infinite radiance seen in written nodes (mapped to finite values). */
    public synchronized long nonFiniteCorners() {
        return nonFiniteCorners;
    }

    public synchronized long[] instancesPerLevel() {
        return instancesPerLevel.clone();
    }

    /** Buckets finished but waiting for an earlier one; non-zero after a render means one was lost. */
    public synchronized int pendingBuckets() {
        return waiting.size();
    }

    private static final class Rows {
        private final int width;
        private double[] data;
        private int size;

        Rows(int width) {
            this.width = width;
            this.data = new double[width * 256];
        }

        void add(double[] features, double score) {
            if (size + width > data.length) {
                data = Arrays.copyOf(data, data.length * 2);
            }
            System.arraycopy(features, 0, data, size, width - 1);
            data[size + width - 1] = score;
            size += width;
        }

        double[] trimmed() {
            return Arrays.copyOf(data, size);
        }
    }
}
