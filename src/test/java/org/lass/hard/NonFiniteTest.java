package org.lass.hard;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.TreeMap;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.image.ImageBuffer;
import org.lass.learning.TrainingObserver;
import org.lass.metrics.ErrorMetrics;
import org.lass.metrics.ErrorReport;
import org.lass.model.ModelFile;
import org.lass.model.RefineClassifier;
import org.lass.sampling.Policies;
import org.lass.sampling.RenderSession;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.Renderer;
import org.lass.features.FeatureSet;
import org.lass.render.LabelSettings;
import org.lass.render.RenderJob;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.testkit.SessionRender;
import weka.core.Instance;
import weka.core.Instances;
import weka.core.converters.ArffLoader;

/**
 * The scene whose shader returns NaN and +infinity: non-finite samples are counted and reported,
 * never reach features, labels, Weka or the model, and reach the output pixels exactly as in
 * Sunflow's own sampler.
 */
@Timeout(value = 60, unit = TimeUnit.SECONDS)
class NonFiniteTest {
    static final Path SCENE = Hard.scene("nonfinite.java");

    @TempDir
    static Path shared;
    static JobRun training;

    @TempDir
    Path folder;

    @BeforeAll
    static void train() {
        training = Hard.render(Hard.train(Hard.job(SCENE).withLabels(LabelSettings.DEFAULT.withThreshold(Hard.THRESHOLD)),
            shared.resolve("nf.model"), FeatureSet.EXTENDED, shared.resolve("nf.arff")));
    }

    @Test
    void lassSamplerCountsAndReportsNonFiniteSamples() {
        for (Policies policy : new Policies[] {Policies.FULL, Policies.CONTRAST, Policies.ORACLE}) {
            JobRun r = Hard.render(Hard.job(SCENE).withPolicy(Jobs.policy(policy)));
            assertTrue(r.session().nonFiniteSamples() > 0, policy + ": " + r.session());
        }
        JobRun clean = Hard.render(Hard.job(Hard.scene("hdr.sc")).withPolicy(Jobs.policy(Policies.FULL)));
        assertEquals(0, clean.session().nonFiniteSamples(), clean.session().toString());
    }

    /** Sunflow warns once per non-finite sample; at the default verbosity lass shows a few copies only. */
    @Test
    void repeatedWarningsAreShownAFewTimes() {
        // The scene's own settings at Sunflow's default verbosity (warnings), as a render without -v shows them.
        JobRun r = Hard.render(RenderJob.of(SCENE).withPolicy(Jobs.policy(Policies.FULL)));
        long nan = r.err().lines().filter(l -> l.contains("NaN shading sample")).count();
        long inf = r.err().lines().filter(l -> l.contains("Inf shading sample")).count();
        assertTrue(nan >= 1 && nan <= 3 && inf >= 1 && inf <= 3, r.err());
        assertTrue(r.err().contains("further copies not shown"), r.err());
        assertTrue(r.err().lines().count() <= 6, r.err());
    }

    @Test
    void trainingMapsNonFiniteCornersToFiniteFeatures() throws IOException {
        long nonFiniteCorners = training.session().trainingDump().nonFiniteCorners();
        assertTrue(nonFiniteCorners > 0, "non-finite corners must be counted:\n" + training.session().toString());

        // The same count from the observer itself, and every instance it hands on is finite.
        LoadedScene scene = Hard.load(SCENE);
        FeatureSchema schema = FeatureSchema.of(FeatureSet.EXTENDED);
        long[] rows = {0};
        TrainingObserver observer = new TrainingObserver(schema, new org.lass.features.LabelRule(LabelKind.MSE, 0.05, 1.0), (features, score, refine) -> {
            for (double v : features) {
                assertTrue(Double.isFinite(v), "feature " + v);
            }
            rows[0]++;
        });
        SessionRender.render(scene, new RenderSession("full", Policies.factory("full", new org.lass.features.LabelRule(LabelKind.MEAN, 0, 1.0)))
            .addObserver(observer), new RenderOptions());
        assertTrue(observer.nonFiniteCorners() > 0);
        assertEquals(nonFiniteCorners, observer.nonFiniteCorners(), "the MEAN and MSE runs see the same corners");
        assertEquals(training.session().trainingDump().instances(), rows[0]);
    }

    @Test
    void arffAndModelSeeOnlyFiniteValues() throws IOException {
        ArffLoader loader = new ArffLoader();
        loader.setFile(shared.resolve("nf.arff").toFile());
        Instances data = loader.getDataSet();
        assertTrue(data.numInstances() > 1000);
        ModelFile model = ModelFile.load(shared.resolve("nf.model"));
        RefineClassifier weka = model.backend(false);
        RefineClassifier compiled = model.backend(true);
        double[] features = new double[data.numAttributes() - 1];
        for (Instance row : data) {
            for (int a = 0; a < data.numAttributes(); a++) {
                assertTrue(!row.isMissing(a) && Double.isFinite(row.value(a)), data.attribute(a).name());
            }
            for (int a = 0; a < features.length; a++) {
                features[a] = row.value(a);
            }
            double p = weka.probabilityOfRefine(features);
            assertTrue(p >= 0 && p <= 1, "probability " + p);
            assertEquals(p, compiled.probabilityOfRefine(features), 1e-9, "back ends agree");
        }
    }

    /**
     * Sunflow's pixel filter carries NaN (and 0 x infinity = NaN) into output pixels; lass's sampler
     * does the same float for float. The PNG writer then stores 0 for a NaN channel.
     */
    @Test
    void nonFinitePixelsAreThoseOfStockSunflowAndThePngStoresZero() throws IOException {
        LoadedScene scene = Hard.load(SCENE);
        scene.apply(new RenderOptions().sampler("bucket").antiAliasing(2, 2));
        CapturingDisplay stock = new CapturingDisplay();
        Renderer.render(scene, stock);
        CapturingDisplay full = SessionRender.render(scene, new RenderSession("full", Policies.factory("full", new org.lass.features.LabelRule(LabelKind.MEAN, 0, 1.0))),
            new RenderOptions().antiAliasing(0, 2));
        assertArrayEquals(stock.rgbPixels(), full.rgbPixels(), "NaN for NaN, bit for bit");
        ImageBuffer image = Hard.image(full);
        assertTrue(image.nonFinitePixelCount() > 0);

        Path png = folder.resolve("nf.png");
        Hard.render(Hard.writing(Hard.job(SCENE).withPolicy(Jobs.policy(Policies.FULL)), png));
        int[] written = Hard.pixels(png);
        float[] rgb = full.rgbPixels();
        TreeMap<String, Integer> seen = new TreeMap<>();
        for (int p = 0; p < written.length; p++) {
            for (int c = 0; c < 3; c++) {
                float v = rgb[3 * p + c];
                int stored = (written[p] >> (16 - 8 * c)) & 0xff;
                if (Float.isNaN(v)) {
                    assertEquals(0, stored, "NaN channel " + c + " of pixel " + p);
                    seen.merge("NaN", 1, Integer::sum);
                } else if (Float.isInfinite(v)) {
                    assertEquals(v > 0 ? 255 : 0, stored, v + " in channel " + c + " of pixel " + p);
                    seen.merge(v > 0 ? "+inf" : "-inf", 1, Integer::sum);
                }
            }
            assertEquals(0xff, written[p] >>> 24, "opaque");
        }
        System.out.println("nonfinite.java output channels: " + seen);
        assertTrue(seen.containsKey("NaN"));
    }

    @Test
    void errorReportCountsNonFinitePixels() {
        LoadedScene scene = Hard.load(SCENE);
        ImageBuffer full = Hard.image(SessionRender.render(scene, new RenderSession("full",
            Policies.factory("full", new org.lass.features.LabelRule(LabelKind.MEAN, 0, 1.0))), new RenderOptions()));
        ImageBuffer oracle = Hard.image(SessionRender.render(scene, new RenderSession("oracle",
            Policies.factory("oracle", new org.lass.features.LabelRule(LabelKind.MEAN, 0.05, 1.0))), new RenderOptions()));
        ErrorReport report = ErrorMetrics.compare(oracle, full);
        long either = 0;
        for (int y = 0; y < full.height(); y++) {
            for (int x = 0; x < full.width(); x++) {
                if (!full.isFinite(x, y) || !oracle.isFinite(x, y)) {
                    either++;
                }
            }
        }
        assertTrue(either > 0);
        assertEquals(either, report.nonFinitePixels());
        assertTrue(Double.isFinite(report.rmse()) && Double.isFinite(report.psnr()), report.format());
        assertTrue(report.maxPixelError() <= 3);
    }
}
