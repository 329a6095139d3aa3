package org.lass.gui;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;

import org.lass.features.FeatureExtractor;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelRule;
import org.lass.features.NodeLabel;
import org.lass.grid.Node;
import org.lass.grid.SampleGrid;
import org.lass.model.RefineClassifier;
import org.lass.render.Rendered;
import org.lass.sampling.BucketGeometry;
import org.lass.sampling.FullPolicy;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.RefinePolicy;
import org.lass.sampling.RenderSession;
import org.lass.sampling.SamplerSettings;

/**
 * The pixel inspector: which nodes of the refinement tree cover a pixel, with each node's level,
 * corner colours, features, the model's output, the decision and the oracle's label. The render
 * kept no nodes, so the inspector renders the pixel's bucket again, alone, with the same scene,
 * settings and policy ({@link Rendered#renderAgain}, {@link RenderSession#onlyBuckets}): a sample
 * depends on its grid point only, so the replayed nodes are the render's (the report carries the
 * replay's sample count of the pixel, to compare with the render's). Decisions are recorded as the
 * policy makes them, and features are computed at that moment from what the refiner had traced. The
 * oracle's label comes from a second replay of the bucket at full depth. Runs Sunflow: call it on
 * the renderer's thread.
 */
public final class PixelInspector {
    private PixelInspector() {
    }

    /**
     * One node that covers the pixel.
     *
     * @param level the node's level (0 = one pixel)
     * @param gridX the node's corner in the bucket's grid of subpixel corners
     * @param gridY see gridX
     * @param step its side in subpixels
     * @param corners display-referred RGB of corners 00, 01, 10, 11 (12 numbers)
     * @param featureNames names of {@code features}
     * @param features the node's features when it was decided
     * @param modelOutput the model's probability of refine (or predicted score), null without a model
     * @param refined the policy's decision
     * @param oracleScore the label score from the full-depth samples
     * @param oracleThreshold the label threshold at this level
     */
    public record NodeReport(int level, int gridX, int gridY, int step, double[] corners, List<String> featureNames,
            double[] features, Double modelOutput, boolean refined, double oracleScore, double oracleThreshold) {
        /** The oracle's label: refine when the score exceeds the level's threshold. */
        public boolean oracleRefine() {
            return oracleScore > oracleThreshold;
        }
    }

    /**
     * What the inspector found for pixel (x, y).
     *
     * @param policy the policy that decided the bucket
     * @param replayedSamples primary samples in the pixel in the replay (the render's count, when replay is exact)
     * @param nodes the decided nodes that cover the pixel, coarsest first
     */
    public record PixelReport(int x, int y, int bucketX, int bucketY, String policy, int replayedSamples,
            List<NodeReport> nodes) {
        /** A few lines of text for the inspector pane. */
        public String text(int renderSamples) {
            StringBuilder out = new StringBuilder();
            out.append(String.format(Locale.ROOT, "pixel (%d, %d), bucket (%d, %d), policy %s%n", x, y, bucketX,
                    bucketY, policy));
            out.append(String.format(Locale.ROOT, "primary samples: %d in the render, %d in the replay%s%n",
                    renderSamples, replayedSamples, renderSamples == replayedSamples ? "" : " (replay differs!)"));
            if (nodes.isEmpty()) {
                out.append("no decided node covers this pixel (aa min = max: nothing to decide)\n");
            }
            for (NodeReport n : nodes) {
                out.append(String.format(Locale.ROOT, "%nlevel %d node at grid (%d, %d), side %d subpixels: %s%n",
                        n.level(), n.gridX(), n.gridY(), n.step(), n.refined() ? "REFINED" : "not refined"));
                double[] c = n.corners();
                out.append(String.format(Locale.ROOT,
                        "  corners 00 %.3f %.3f %.3f | 01 %.3f %.3f %.3f | 10 %.3f %.3f %.3f | 11 %.3f %.3f %.3f%n",
                        c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9], c[10], c[11]));
                if (n.modelOutput() != null) {
                    out.append(String.format(Locale.ROOT, "  model output %.4f%n", n.modelOutput()));
                }
                out.append(String.format(Locale.ROOT, "  oracle: score %.4f vs threshold %.4f -> %s%n",
                        n.oracleScore(), n.oracleThreshold(), n.oracleRefine() ? "refine" : "keep"));
                out.append("  features:");
                for (int i = 13, shown = 0; i < n.features().length; i++, shown++) {
                    if (shown > 0 && shown % 4 == 0) {
                        out.append("\n           ");
                    }
                    out.append(String.format(Locale.ROOT, " %s=%.4g", n.featureNames().get(i), n.features()[i]));
                }
                out.append('\n');
            }
            return out.toString();
        }
    }

    /** What a render leaves for the inspector: the frame it rendered, its settings and policy per bucket. */
    public interface Source {
        /** The rendered frame, whose scene the inspector renders again ({@link Rendered#renderAgain}). */
        Rendered frame();

        SamplerSettings settings();

        /** The policy that rendered bucket (bx, by). */
        PolicyFactory policy(int bx, int by);

        /** Its name, for the report. */
        String policyName(int bx, int by);

        /** The model behind the bucket's policy, or null. */
        RefineClassifier classifier(int bx, int by);

        /** The features the model reads (or the extended set, which reads corners only, without a model). */
        FeatureSchema schema(int bx, int by);

        /** The oracle's label rule. */
        LabelRule rule();
    }

    /** Inspects pixel (x, y) of the render {@code source} describes. */
    public static PixelReport inspect(Source source, int x, int y) {
        SamplerSettings s = source.settings();
        if (x < 0 || y < 0 || x >= s.imageWidth || y >= s.imageHeight) {
            throw new IllegalArgumentException("pixel (" + x + ", " + y + ") lies outside the " + s.imageWidth + "x"
                    + s.imageHeight + " image");
        }
        int bx = x / s.bucketSize;
        int by = y / s.bucketSize;
        RefineClassifier classifier = source.classifier(bx, by);
        FeatureSchema schema = classifier != null ? source.schema(bx, by) : FeatureSchema.of(FeatureSet.EXTENDED);
        List<Recorded> decisions = new ArrayList<>();
        PolicyFactory base = source.policy(bx, by);
        PolicyFactory recording = settings -> new Recording(base.create(settings), schema, classifier, decisions);
        Capture replay = replay(source.frame(), recording, s, bx, by);
        Capture full = replay(source.frame(), settings -> new FullPolicy(), s, bx, by);

        BucketGeometry g = replay.geometry;
        int sps = s.subpixelsPerPixel;
        int gx = g.gridXOfPixel(x - g.x0());
        int gy = g.gridYOfPixel(y - g.y0());
        int samples = 0;
        for (int j = 0; j < sps; j++) {
            for (int i = 0; i < sps; i++) {
                if (replay.grid.isSampled(replay.grid.index(gx + i, gy + j))) {
                    samples++;
                }
            }
        }
        LabelRule rule = source.rule();
        Node fullNode = new Node();
        List<NodeReport> nodes = new ArrayList<>();
        List<Recorded> covering;
        synchronized (decisions) {
            covering = decisions.stream()
                    .filter(d -> d.x < gx + sps && d.x + d.step > gx && d.y < gy + sps && d.y + d.step > gy)
                    .sorted(Comparator.comparingInt((Recorded d) -> d.level).thenComparingInt(d -> d.y)
                            .thenComparingInt(d -> d.x))
                    .toList();
        }
        for (Recorded d : covering) {
            fullNode.set(full.grid, d.x, d.y, d.step, d.level, 0f);
            double score = NodeLabel.score(rule.kind(), fullNode);
            nodes.add(new NodeReport(d.level, d.x, d.y, d.step, d.corners, schema.names(), d.features, d.output,
                    d.refined, score, rule.thresholdAt(d.level)));
        }
        return new PixelReport(x, y, bx, by, source.policyName(bx, by), samples * s.samplesPerPoint, nodes);
    }

    /** Renders bucket (bx, by) of {@code frame}'s scene again, alone, with {@code policy}; returns its grid. */
    private static Capture replay(Rendered frame, PolicyFactory policy, SamplerSettings s, int bx, int by) {
        Capture capture = new Capture();
        int bucketsX = (s.imageWidth + s.bucketSize - 1) / s.bucketSize;
        int bucketsY = (s.imageHeight + s.bucketSize - 1) / s.bucketSize;
        boolean[] only = new boolean[bucketsX * bucketsY];
        only[bx + by * bucketsX] = true;
        frame.renderAgain(new RenderSession("inspector", policy).onlyBuckets(bucketsX, bucketsY, only)
                .addObserver((sequence, geometry, grid) -> {
                    capture.geometry = geometry;
                    capture.grid = grid;
                }));
        if (capture.grid == null) {
            throw new IllegalStateException("the replay of bucket (" + bx + ", " + by + ") rendered nothing");
        }
        return capture;
    }

    private static final class Capture {
        volatile BucketGeometry geometry;
        volatile SampleGrid grid;
    }

    private record Recorded(int x, int y, int step, int level, double[] corners, double[] features, Double output,
            boolean refined) {
    }

    /** The bucket's policy, recording each decision with the node's features at that moment. */
    private static final class Recording implements RefinePolicy {
        private final RefinePolicy inner;
        private final FeatureExtractor extractor;
        private final RefineClassifier classifier;
        private final List<Recorded> out;

        Recording(RefinePolicy inner, FeatureSchema schema, RefineClassifier classifier, List<Recorded> out) {
            this.inner = inner;
            this.extractor = new FeatureExtractor(schema);
            this.classifier = classifier == null ? null : classifier.copyForThread();
            this.out = out;
        }

        @Override
        public String name() {
            return inner.name();
        }

        @Override
        public boolean needsFullDepth() {
            return inner.needsFullDepth();
        }

        @Override
        public boolean wantsContext() {
            return inner.wantsContext();
        }

        @Override
        public void beginBucket(SampleGrid fullDepth) {
            inner.beginBucket(fullDepth);
        }

        @Override
        public boolean refine(Node node) {
            boolean refined = inner.refine(node);
            double[] features = new double[extractor.schema().size()];
            extractor.extract(node, features);
            Double output = classifier == null ? null : classifier.probabilityOfRefine(features);
            double[] corners = new double[12];
            System.arraycopy(features, 1, corners, 0, 12);
            synchronized (out) {
                out.add(new Recorded(node.x, node.y, node.step, node.level, corners, features, output, refined));
            }
            return refined;
        }
    }
}
