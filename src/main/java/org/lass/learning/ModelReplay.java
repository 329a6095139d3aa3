package org.lass.learning;

import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.DoubleFunction;
import org.lass.features.FeatureExtractor;
import org.lass.features.LabelRule;
import org.lass.grid.Node;
import org.lass.grid.SampleGrid;
import org.lass.model.RefineClassifier;
import org.lass.sampling.BucketGeometry;
import org.lass.sampling.LearnedPolicy;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.RefinePolicy;
import org.lass.sampling.SamplerSettings;

/**
 * A learned model replayed on a quality match's kept full-depth grids: its output for every
 * decision node of every grid, by level slot and grid point, is computed once, so each cutoff a
 * search tries costs a replay without features or model queries ({@link #at}, {@link #family}).
 */
public final class ModelReplay {
    private final LearnedModel model;
    private final Map<SampleGrid, double[][]> outputs;

    private ModelReplay(LearnedModel model, Map<SampleGrid, double[][]> outputs) {
        this.model = model;
        this.outputs = outputs;
    }

    /** The model's outputs on the given grids (each with its bucket), computed on up to {@code threads} threads. */
    static ModelReplay of(LearnedModel model, List<SampleGrid> grids, List<BucketGeometry> geometries, int threads,
                          SamplerSettings s) {
        double[][][] all = new double[grids.size()][][];
        ThreadLocal<FeatureExtractor> extractors = ThreadLocal.withInitial(() -> new FeatureExtractor(model.schema()));
        ThreadLocal<RefineClassifier> classifiers = ThreadLocal.withInitial(() -> model.classifier().copyForThread());
        ReplayThreads.run(threads, grids.size(), b -> {
            SampleGrid g = grids.get(b);
            BucketGeometry w = geometries.get(b);
            double[][] out = new double[s.decisionLevels()][g.width * g.height];
            Node node = new Node();
            double[] features = new double[model.schema().size()];
            for (int x = w.windowX0(); x < w.windowX1(); x += s.maxStep) {
                for (int y = w.windowY0(); y < w.windowY1(); y += s.maxStep) {
                    score(s, g, node, x, y, s.maxStep, s.topThreshold, extractors.get(), classifiers.get(), features, out);
                }
            }
            all[b] = out;
        });
        Map<SampleGrid, double[][]> byGrid = new IdentityHashMap<>();
        for (int b = 0; b < all.length; b++) {
            byGrid.put(grids.get(b), all[b]);
        }
        return new ModelReplay(model, byGrid);
    }

    private static void score(SamplerSettings s, SampleGrid g, Node node, int x, int y, int step, float contrast,
                              FeatureExtractor extractor, RefineClassifier classifier, double[] features, double[][] out) {
        if (step <= s.minStep) {
            return;
        }
        int level = s.levelOf(step);
        node.set(g, x, y, step, level, contrast).topStep(s.maxStep);
        extractor.extract(node, features);
        out[level - s.levelOf(s.maxStep)][x + y * g.width] = classifier.probabilityOfRefine(features);
        int half = step >> 1;
        score(s, g, node, x, y, half, contrast * 2, extractor, classifier, features, out);
        score(s, g, node, x + half, y, half, contrast * 2, extractor, classifier, features, out);
        score(s, g, node, x, y + half, half, contrast * 2, extractor, classifier, features, out);
        score(s, g, node, x + half, y + half, half, contrast * 2, extractor, classifier, features, out);
    }

    /** The replayed policy of the model at {@code cutoff}. */
    public PolicyFactory at(double cutoff) {
        return s -> new ReplayedModel(model, cutoff, outputs, s);
    }

    /** The family of the model's replayed policies over its cutoff search range ({@link LearnedModel#cutoffAt}). */
    public DoubleFunction<PolicyFactory> family() {
        return u -> at(model.cutoffAt(u));
    }

    /**
     * A learned policy replayed from its outputs computed on the full-depth grid: it decides as
     * {@link LearnedPolicy} with the same model, cutoff and spread would, without a query.
     */
    private static final class ReplayedModel implements RefinePolicy {
        private final Map<SampleGrid, double[][]> outputs;
        private final boolean context;
        private final boolean score;
        private final double cutoff;
        private final double spread;
        private final double[] levelThresholds;
        private final int topLevel;
        private double[][] current;

        ReplayedModel(LearnedModel model, double cutoff, Map<SampleGrid, double[][]> outputs, SamplerSettings s) {
            this.outputs = outputs;
            this.context = model.schema().featureSet().needsContext();
            this.score = model.classifier().predictsScore();
            this.cutoff = cutoff;
            this.spread = model.spread();
            this.topLevel = s.levelOf(s.maxStep);
            this.levelThresholds = new double[s.decisionLevels()];
            for (int slot = 0; slot < levelThresholds.length; slot++) {
                levelThresholds[slot] = cutoff * LabelRule.levelFactor(model.levelScale(), topLevel + slot);
            }
        }

        @Override
        public String name() {
            return "learned (replayed)";
        }

        /** Asks for the full-depth grid only to know which bucket's outputs to read; nothing is traced. */
        @Override
        public boolean needsFullDepth() {
            return true;
        }

        @Override
        public boolean wantsContext() {
            return context;
        }

        @Override
        public void beginBucket(SampleGrid fullDepth) {
            current = outputs.get(fullDepth);
            if (current == null) {
                throw new IllegalStateException("no model outputs for this bucket");
            }
        }

        @Override
        public boolean refine(Node node) {
            int slot = node.level - topLevel;
            double v = current[slot][node.x + node.y * node.grid.width];
            return score ? v >= levelThresholds[slot] : LearnedPolicy.refines(v, node, cutoff, spread);
        }
    }
}
