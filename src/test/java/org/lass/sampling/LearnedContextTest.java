package org.lass.sampling;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.lass.image.ImageBuffer;
import org.lass.learning.TrainingObserver;
import org.lass.metrics.ErrorMetrics;
import org.lass.metrics.ErrorReport;
import org.lass.model.ModelInfo;
import org.lass.model.ModelTarget;
import org.lass.model.RefineClassifier;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.SceneLoader;
import org.lass.testkit.ProjectDir;
import org.lass.testkit.SessionRender;
import org.lass.training.ArffStreamWriter;
import org.lass.training.Balance;
import org.lass.training.Trainer;
import org.lass.training.TrainerOptions;
import org.lass.training.TrainingResult;

/**
 * Context models end to end on a small render of gumbo_teapot: trained from the training pass,
 * queried while rendering. The compiled REPTree answers exactly as Weka's on every node the render
 * decides, and the learned renders take fewer samples than full depth with an error inside bounds
 * set from measurement (with a margin).
 */
@Timeout(value = 240, unit = TimeUnit.SECONDS)
class LearnedContextTest {
    private static final Path PROJECT = ProjectDir.path();
    private static final int W = 96;
    private static final int H = 54;
    private static final LabelRule RULE = new LabelRule(LabelKind.MEAN, 0.05, 2);
    private static final FeatureSchema SCHEMA = FeatureSchema.of(FeatureSet.CONTEXT);

    @TempDir
    static Path folder;
    static LoadedScene scene;
    static FullDepthStore store;
    static ImageBuffer reference;
    static double fullSamples;
    static TrainingResult score;
    static TrainingResult classes;

    @BeforeAll
    static void train() throws Exception {
        scene = SceneLoader.load(PROJECT.resolve("scenes/gumbo_teapot.sc"));
        store = new FullDepthStore();
        ModelInfo info = ModelInfo.builder().featureSet(FeatureSet.CONTEXT).labelKind(RULE.kind()).aaDepths(0, 2)
            .threshold(RULE.threshold()).levelScale(RULE.levelScale()).trainingScene("gumbo_teapot.sc", "test").build();
        Path scoreArff = folder.resolve("score.arff.gz");
        Path classArff = folder.resolve("class.arff.gz");
        RenderSession full = new RenderSession("full", s -> new FullPolicy()).addObserver(store);
        try (ArffStreamWriter s = new ArffStreamWriter(scoreArff, SCHEMA, info.toBuilder().target(ModelTarget.SCORE)
                .build(), ModelTarget.SCORE);
             ArffStreamWriter c = new ArffStreamWriter(classArff, SCHEMA, info.toBuilder().target(ModelTarget.CLASS)
                .build(), ModelTarget.CLASS)) {
            full.addObserver(new TrainingObserver(SCHEMA, RULE, s::write));
            full.addObserver(new TrainingObserver(SCHEMA, RULE, c::write));
            reference = render(full).toLinearImage();
        }
        fullSamples = full.primarySamplesPerPixel();
        score = Trainer.trainFromArff(scoreArff, folder.resolve("score.model"), options("reptree", Balance.NONE), null);
        classes = Trainer.trainFromArff(classArff, folder.resolve("class.model"), options("j48 -M 25", Balance.WEIGHT),
            null);
    }

    private static TrainerOptions options(String classifier, Balance balance) {
        TrainerOptions o = new TrainerOptions();
        o.classifier = classifier;
        o.balance = balance;
        o.folds = 2;
        o.maxInstances = 50_000;
        return o;
    }

    private static CapturingDisplay render(RenderSession session) {
        return SessionRender.render(scene, session, new RenderOptions().resolution(W, H).antiAliasing(0, 2).filter("gaussian")
            .threads(2));
    }

    /** Queries the compiled back end, checks Weka's answer for the same features, counts both. */
    private static final class Compare implements RefineClassifier {
        final RefineClassifier compiled;
        final RefineClassifier weka;
        final AtomicLong queries;
        final AtomicLong mismatches;

        Compare(RefineClassifier compiled, RefineClassifier weka, AtomicLong queries, AtomicLong mismatches) {
            this.compiled = compiled;
            this.weka = weka;
            this.queries = queries;
            this.mismatches = mismatches;
        }

        @Override
        public double probabilityOfRefine(double[] features) {
            double c = compiled.probabilityOfRefine(features);
            double w = weka.probabilityOfRefine(features);
            queries.incrementAndGet();
            if (Double.doubleToLongBits(c) != Double.doubleToLongBits(w)) {
                mismatches.incrementAndGet();
            }
            return c;
        }

        @Override
        public RefineClassifier copyForThread() {
            return new Compare(compiled.copyForThread(), weka.copyForThread(), queries, mismatches);
        }

        @Override
        public int featureCount() {
            return compiled.featureCount();
        }

        @Override
        public boolean predictsScore() {
            return compiled.predictsScore();
        }

        @Override
        public String describe() {
            return "compare";
        }
    }

    @Test
    void compiledRepTreeEqualsWekaOnEveryNodeOfARender() {
        RefineClassifier compiled = score.model().backend(true);
        RefineClassifier weka = score.model().backend(false);
        assertTrue(compiled.describe().contains("compiled REPTree"), compiled.describe());
        assertTrue(compiled.predictsScore() && weka.predictsScore());
        AtomicLong queries = new AtomicLong();
        AtomicLong mismatches = new AtomicLong();
        render(new RenderSession("learned", LearnedPolicy.factory(SCHEMA,
            new Compare(compiled, weka, queries, mismatches), 0.025, RULE.levelScale())));
        assertTrue(queries.get() > 5000, "decisions: " + queries.get());
        assertEquals(0, mismatches.get(), "compiled and Weka answers differ on " + mismatches.get() + " of "
            + queries.get() + " nodes");
    }

    @Test
    void contextModelsTakeFewerSamplesThanFullWithBoundedError() {
        // Measured at 96x54 (full depth 18.55 samples/px): score model at threshold 0.025 8.43 samples/px at 44.2 dB,
        // J48 at cutoff 0.3 7.68 at 44.1 dB; the bounds leave room for a different but sound model.
        RenderSession byScore = new RenderSession("learned",
            LearnedPolicy.factory(SCHEMA, score.model().backend(true), 0.025, RULE.levelScale())).replayFrom(store);
        ErrorReport scoreError = ErrorMetrics.compare(render(byScore).toLinearImage(), reference);
        RenderSession byClass = new RenderSession("learned",
            LearnedPolicy.factory(SCHEMA, classes.model().backend(true), 0.3)).replayFrom(store);
        ErrorReport classError = ErrorMetrics.compare(render(byClass).toLinearImage(), reference);
        String measured = String.format(java.util.Locale.ROOT, "full %.2f; score %.2f samples/px %.2f dB; class %.2f"
            + " samples/px %.2f dB", fullSamples, byScore.primarySamplesPerPixel(), scoreError.psnr(),
            byClass.primarySamplesPerPixel(), classError.psnr());
        System.out.println("LearnedContextTest measured: " + measured);
        assertTrue(byScore.primarySamplesPerPixel() < 0.6 * fullSamples, measured);
        assertTrue(byClass.primarySamplesPerPixel() < 0.6 * fullSamples, measured);
        assertTrue(scoreError.psnr() > 41, measured);
        assertTrue(classError.psnr() > 41, measured);
    }
}
