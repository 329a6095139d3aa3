package org.lass.hard;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.metrics.ErrorMetrics;
import org.lass.metrics.ErrorReport;
import org.lass.image.ImageBuffer;
import org.lass.model.ModelFile;
import org.lass.render.LabelSettings;
import org.lass.render.RenderJob;
import org.lass.sampling.LearnedPolicy;
import org.lass.sampling.Policies;
import org.lass.sampling.RenderSession;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import weka.core.Instance;
import weka.core.Instances;
import weka.core.converters.ArffLoader;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.testkit.SessionRender;

/**
 * Every hard scene through lass: no crash or hang, the same bytes from repeated runs and any thread
 * count, {@code full} equal to Sunflow's stock sampler, finite training instances, and oracle and
 * learned errors within the bounds measured for each scene.
 */
@Timeout(value = 60, unit = TimeUnit.SECONDS)
class HardScenesTest {
    /** The hard scenes with their measured error bounds (see docs/robustness.md for the figures). */
    static final List<Hard.Scene> SCENES = List.of(
        new Hard.Scene("thin_hair.sc", 45, 30, 0.09),
        new Hard.Scene("wireframe.java", 42, 42, 0.01),
        new Hard.Scene("moire.sc", 43, 43, 0.01),
        new Hard.Scene("hdr.sc", 54, 55, 0.01),
        new Hard.Scene("deep_glass.sc", 45, 46, 0.01),
        new Hard.Scene("nonfinite.java", 60, 65, 0.01),
        new Hard.Scene("empty.sc", Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, 0),
        new Hard.Scene("looking_away.sc", Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, 0));

    @TempDir
    static Path shared;
    /** Per scene: the training render (full-depth image, ARFF and model written into {@link #shared}). */
    static final Map<String, JobRun> TRAINING = new HashMap<>();
    static final StringBuilder MEASURED = new StringBuilder();

    @TempDir
    Path folder;

    static List<Hard.Scene> scenes() {
        return SCENES;
    }

    static Path model(Hard.Scene s) {
        return shared.resolve(s.name() + ".model");
    }

    static Path arff(Hard.Scene s) {
        return shared.resolve(s.name() + ".arff");
    }

    static Path fullPng(Hard.Scene s) {
        return shared.resolve(s.name() + "-full.png");
    }

    /**
     * The scene's one model, trained on first use: extended features, T = 0.05, 3 folds, Weka's default
     * pruning. A scene whose training fails fails the tests that need it, not the others.
     */
    static synchronized JobRun training(Hard.Scene s) {
        JobRun run = TRAINING.get(s.file());
        if (run == null) {
            RenderJob job = Hard.job(s.path()).withLabels(LabelSettings.DEFAULT.withThreshold(Hard.THRESHOLD));
            run = Hard.render(Hard.train(Hard.writing(job, fullPng(s)), model(s), FeatureSet.EXTENDED, arff(s)));
            TRAINING.put(s.file(), run);
        }
        return run;
    }

    @AfterAll
    static void printMeasured() {
        System.out.print(MEASURED);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("scenes")
    void trainsWithFiniteInstances(Hard.Scene s) throws IOException {
        JobRun training = training(s);
        assertTrue(Files.size(model(s)) > 0);
        ArffLoader loader = new ArffLoader();
        loader.setFile(arff(s).toFile());
        Instances data = loader.getDataSet();
        long instances = (long) training.session().trainingDump().instances();
        assertEquals(instances, data.numInstances());
        assertTrue(data.numInstances() > 0);
        for (Instance row : data) {
            for (int a = 0; a < data.numAttributes(); a++) {
                double v = row.value(a);
                assertTrue(Double.isFinite(v) && !row.isMissing(a),
                    s + ": attribute " + data.attribute(a).name() + " of an instance is " + v);
            }
        }
    }

    /**
     * {@code --policy full -aa 0 D} against Sunflow's {@code -sampler bucket -aa D D}, and
     * {@code --policy contrast} against {@code -sampler bucket}: the same PNG bytes.
     */
    @ParameterizedTest(name = "{0}")
    @MethodSource("scenes")
    void fullAndContrastEqualStock(Hard.Scene s) throws IOException {
        Path stock = folder.resolve("stock.png");
        Path full = folder.resolve("full.png");
        RenderJob job = Hard.job(s.path());
        Hard.render(Hard.writing(job.withImage(Hard.STOCK.withAntiAliasing(2, 2)), stock));
        JobRun lass = Hard.render(Hard.writing(job.withImage(Hard.OWN.withAntiAliasing(0, 2))
            .withPolicy(Jobs.policy(Policies.FULL)), full));
        assertArrayEquals(Files.readAllBytes(stock), Files.readAllBytes(full), s + ": full differs from stock");
        // Sunflow's own adaptive refinement and lass's contrast policy: the same bytes.
        Path stockAdaptive = folder.resolve("stock02.png");
        Path contrast = folder.resolve("contrast.png");
        Hard.render(Hard.writing(job.withImage(Hard.STOCK), stockAdaptive));
        Hard.render(Hard.writing(job.withPolicy(Jobs.policy(Policies.CONTRAST)), contrast));
        assertArrayEquals(Files.readAllBytes(stockAdaptive), Files.readAllBytes(contrast), s + ": contrast differs from stock");
        // The training render is a full render too.
        assertArrayEquals(Files.readAllBytes(stock), Files.readAllBytes(fullPng(s)), s + ": training image differs");
        assertEquals(training(s).session().gridSamplesPerPixel(),
            lass.session().gridSamplesPerPixel());
    }

    /** Stock and lass renders give the same bytes twice over and with 1 or 2 threads. */
    @ParameterizedTest(name = "{0}")
    @MethodSource("scenes")
    void sameBytesAcrossRunsAndThreads(Hard.Scene s) throws IOException {
        training(s);
        RenderJob job = Hard.job(s.path());
        Map<String, RenderJob> variants = new java.util.LinkedHashMap<>();
        variants.put("stock", job.withImage(Hard.STOCK));
        variants.put("contrast", job.withPolicy(Jobs.policy(Policies.CONTRAST)));
        variants.put("oracle", Hard.oracle(job, Hard.THRESHOLD));
        variants.put("adaptive", job.withPolicy(Hard.learned(model(s))));
        for (Map.Entry<String, RenderJob> variant : variants.entrySet()) {
            byte[] first = null;
            for (int threads : new int[] {1, 2, 2}) {
                Path png = folder.resolve("t.png");
                RenderJob v = variant.getValue();
                Hard.render(Hard.writing(v.withImage(v.image().withThreads(threads)), png));
                byte[] bytes = Files.readAllBytes(png);
                if (first == null) {
                    first = bytes;
                } else {
                    assertArrayEquals(first, bytes, s + " " + variant.getKey() + " with " + threads + " threads");
                }
            }
        }
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("scenes")
    void oracleAndLearnedStayWithinMeasuredBounds(Hard.Scene s) throws IOException {
        training(s);
        LoadedScene scene = Hard.load(s.path());
        ImageBuffer full = Hard.image(SessionRender.render(scene, new RenderSession("full",
            Policies.factory("full", new org.lass.features.LabelRule(LabelKind.MEAN, 0, 1.0))), new RenderOptions()));
        RenderSession oracleSession = new RenderSession("oracle",
            Policies.factory("oracle", new org.lass.features.LabelRule(LabelKind.MEAN, Hard.THRESHOLD, 1.0)));
        ImageBuffer oracle = Hard.image(SessionRender.render(scene, oracleSession, new RenderOptions()));
        ModelFile modelFile = ModelFile.load(model(s));
        RenderSession learnedSession = new RenderSession("learned",
            LearnedPolicy.factory(modelFile.schema(), modelFile.backend(true), 0.5));
        ImageBuffer learned = Hard.image(SessionRender.render(scene, learnedSession, new RenderOptions()));

        ErrorReport oracleError = compareFinite(oracle, full);
        ErrorReport learnedError = compareFinite(learned, full);
        MEASURED.append(String.format(Locale.ROOT, "measured %-16s oracle %6.2f dB %4d visible %6.3f spp | learned %6.2f dB"
                + " %4d visible %6.3f spp | full %6.3f spp | non-finite pixels full %d oracle %d learned %d%n",
            s.file(), oracleError.psnr(), oracleError.visibleErrorPixels(), oracleSession.primarySamplesPerPixel(),
            learnedError.psnr(), learnedError.visibleErrorPixels(), learnedSession.primarySamplesPerPixel(),
            training(s).session().gridSamplesPerPixel(), full.nonFinitePixelCount(),
            oracle.nonFinitePixelCount(), learned.nonFinitePixelCount()));
        assertTrue(oracleError.psnr() >= s.oracleMinPsnr(), s + " oracle " + oracleError.format());
        assertTrue(learnedError.psnr() >= s.learnedMinPsnr(), s + " learned " + learnedError.format());
        assertTrue(oracleError.visibleErrorFraction() <= s.maxVisibleShare(), s + " oracle " + oracleError.format());
        assertTrue(learnedError.visibleErrorFraction() <= s.maxVisibleShare(), s + " learned " + learnedError.format());
    }

    /** The error over the pixels finite in both images (all of them except in nonfinite.java). */
    static ErrorReport compareFinite(ImageBuffer test, ImageBuffer reference) {
        ImageBuffer[] finite = Hard.finiteOnly(test, reference);
        return ErrorMetrics.compare(finite[0], finite[1]);
    }

    @Test
    void committedTextureIsTheGeneratedOne() throws IOException {
        int[] committed = Hard.pixels(FineCheckerTexture.file(Hard.PROJECT));
        java.awt.image.BufferedImage generated = FineCheckerTexture.generate();
        assertArrayEquals(generated.getRGB(0, 0, generated.getWidth(), generated.getHeight(), null, 0,
            generated.getWidth()), committed, "rerun FineCheckerTexture.main to regenerate the texture");
    }


}
