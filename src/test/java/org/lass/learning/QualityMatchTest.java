package org.lass.learning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.lass.grid.DisplayColour;
import org.lass.image.ImageBuffer;
import org.lass.model.ModelInfo;
import org.lass.model.ModelTarget;
import org.lass.sampling.ContrastPolicy;
import org.lass.sampling.FullPolicy;
import org.lass.sampling.LearnedPolicy;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.RenderSession;
import org.lass.sampling.SamplerSettings;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.SceneLoader;
import org.lass.testkit.ProjectDir;
import org.lass.testkit.SessionRender;
import org.lass.training.Balance;
import org.lass.training.InstanceSample;
import org.lass.training.RenderDefaults;
import org.lass.training.Trainer;

/**
 * The quality match replays policies on recorded full-depth buckets: its samples equal those of a
 * traced render with the same policy, its error equals the squared difference of that render's
 * pixels from the full-depth render's (display colour, computed here from the two images); a
 * model replayed from its precomputed outputs decides as the learned policy does, and the search
 * stops at the largest cutoff that meets its target.
 */
public class QualityMatchTest {
    private static final Path PROJECT = ProjectDir.path();
    public static final int W = 80;
    public static final int H = 48;
    static LoadedScene scene;
    static QualityMatch match;
    public static ImageBuffer full;
    static SamplerSettings settings;
    static int buckets;

    @BeforeAll
    public static void recordFullDepth() {
        scene = SceneLoader.load(PROJECT.resolve("scenes/gumbo_teapot.sc"));
        buckets = LearnBuckets.bucketsAlong(W, 16) * LearnBuckets.bucketsAlong(H, 16);
        match = new QualityMatch(buckets, buckets, 2);
        RenderSession session = new RenderSession("full", s -> new FullPolicy()).addObserver(match);
        full = render(session).toLinearImage();
        settings = session.settings();
        assertEquals(buckets, match.buckets());
    }

    public static CapturingDisplay render(RenderSession session) {
        return SessionRender.render(scene, session, new RenderOptions().resolution(W, H).antiAliasing(0, 2).filter("gaussian")
            .threads(2).bucket(16, "hilbert"));
    }

    @Test
    void replayedContrastCostsWhatATracedContrastRenderCosts() {
        QualityMatch.Cost cost = match.cost(s -> new ContrastPolicy(), settings);
        RenderSession contrast = new RenderSession("contrast", s -> new ContrastPolicy());
        ImageBuffer image = render(contrast).toLinearImage();
        assertEquals(contrast.counters().samplesTaken, cost.samples());
        double expected = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                for (int c = 0; c < 3; c++) {
                    double d = DisplayColour.encodeFast(image.rgb(x, y, c)) - DisplayColour.encodeFast(full.rgb(x, y, c));
                    expected += d * d;
                }
            }
        }
        assertTrue(expected > 0, "contrast should miss something at this size");
        assertEquals(expected, cost.squaredError(), 1e-9 * expected);
        // Full depth replayed is full depth: no error.
        assertEquals(0, match.cost(s -> new FullPolicy(), settings).squaredError());
    }

    /** A context REPTree trained on the recorded buckets, as render --learn trains one. */
    static LearnedModel trained(double spread) {
        FeatureSchema schema = FeatureSchema.of(FeatureSet.CONTEXT);
        LabelRule rule = new LabelRule(LabelKind.MEAN, RenderDefaults.LEARN_THRESHOLD, 2);
        InstanceSample sample = new InstanceSample(20_000, 1, false, RenderDefaults.LEARN_THRESHOLD, 2);
        TrainingObserver observer = new TrainingObserver(schema, rule, sample::accept);
        RenderSession session = new RenderSession("full", s -> new FullPolicy()).addObserver(observer);
        render(session);
        ModelInfo info = ModelInfo.builder().featureSet(FeatureSet.CONTEXT).labelKind(LabelKind.MEAN)
            .threshold(RenderDefaults.LEARN_THRESHOLD).levelScale(2.0).target(ModelTarget.CLASS).build();
        Trainer.FixedTraining t = Trainer.trainFixed(sample, "reptree", Balance.WEIGHT, info);
        assertFalse(t.constant());
        return new LearnedModel(schema, t.model().backend(true), 2, spread, RenderDefaults.LEARN_THRESHOLD);
    }

    @Test
    void aReplayFromPrecomputedOutputsDecidesAsTheLearnedPolicy() {
        for (double spread : new double[] {0, 0.1}) {
            LearnedModel model = trained(spread);
            for (double cutoff : new double[] {0.1, 0.45, 0.8}) {
                QualityMatch.Cost queried = match.cost(LearnedPolicy.factory(model.schema(), model.classifier(), cutoff,
                    2, spread), settings);
                QualityMatch.Cost replayed = match.replayedCost(model, cutoff, settings);
                assertEquals(queried.samples(), replayed.samples(), "cutoff " + cutoff + ", spread " + spread);
                assertEquals(queried.squaredError(), replayed.squaredError(), 0, "cutoff " + cutoff);
            }
        }
    }

    @Test
    void theMatchMeetsItsTargetWithFewestSamples() {
        LearnedModel model = trained(0.1);
        PolicyFactory contrast = s -> new ContrastPolicy();
        QualityMatch.Match plain = match.match(contrast, model, 1, 0.5, settings);
        assertTrue(plain.reached());
        assertTrue(plain.cost().squaredError() <= plain.reference().squaredError());
        // A little more cutoff (fewer samples) breaks the target: the bisection stopped at the edge.
        QualityMatch.Cost above = match.replayedCost(model, plain.cutoff() + 1.0 / (1 << QualityMatch.SEARCH_STEPS), settings);
        assertTrue(above.squaredError() > plain.reference().squaredError() || plain.cutoff() >= 1 - 1e-3,
            "cutoff " + plain.cutoff() + " is not the largest that meets the target");
        // More slack allows fewer samples; more confidence asks for more.
        QualityMatch.Match slack = match.match(contrast, model, 1.5, 0.5, settings);
        assertTrue(slack.cutoff() >= plain.cutoff() && slack.cost().samples() <= plain.cost().samples());
        QualityMatch.Match sure = match.match(contrast, model, 1, 0.9, settings);
        assertTrue(sure.cutoff() <= plain.cutoff() && sure.cost().samples() >= plain.cost().samples());
        // Full depth as the reference: no cutoff of a model reaches zero error.
        QualityMatch.Match none = match.match(s -> new FullPolicy(), model, 1, 0.5, settings);
        assertFalse(none.reached());
        assertEquals(0, none.cutoff());
    }

    @Test
    void theRatioQuantileReadsTheBootstrap() {
        double[] a = {1, 4, 2, 8, 0.5};
        double[] twice = {2, 8, 4, 16, 1};
        assertEquals(1, QualityMatch.ratioQuantile(a, a, 0.9), 1e-12);
        assertEquals(2, QualityMatch.ratioQuantile(twice, a, 0.75), 1e-12);
        double[] mixed = {1, 4, 2, 8, 0.5};
        double[] ref = {2, 2, 2, 2, 2};
        double median = QualityMatch.ratioQuantile(mixed, ref, 0.5);
        double high = QualityMatch.ratioQuantile(mixed, ref, 0.9);
        assertTrue(high > median, high + " > " + median);
        assertEquals(15.5 / 10, median, 0.4);
    }
}
