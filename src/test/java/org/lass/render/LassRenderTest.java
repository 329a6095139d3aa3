package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.features.FeatureSet;
import org.lass.sampling.Policies;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.training.RenderDefaults;

/**
 * lass's policies as typed jobs: against stock renders, training a model on a small scene and
 * rendering with it. The errors of bad lass flags, models and paths: {@code cli.LassFlagsTest}.
 */
class LassRenderTest {
    static final RenderJob GLASS = Jobs.of("glass.sc");
    static final RenderJob EDGES = Jobs.of("edges.sc");
    static final ImageSettings SMALL = Jobs.image(48, 36, 0, 2).withFilter("gaussian");

    @TempDir
    static Path shared;
    static Path model;
    static Path reference;
    static JobRun training;

    @TempDir
    Path folder;

    /** One model, trained once for the tests that use it: J48, extended features, T = 0.02. */
    @BeforeAll
    static void trainModel() {
        model = shared.resolve("glass-j48.model");
        reference = shared.resolve("full.png");
        training = JobRun.of(GLASS.withImage(SMALL).withPolicy(new PolicyChoice.Train(model, null))
            .withLabels(LabelSettings.DEFAULT.withThreshold(0.02))
            .withTraining(new TrainingSettings(null, 3, RenderDefaults.SEED, RenderDefaults.BALANCE, null, false, null,
                FeatureSet.EXTENDED)).withOutputs(Jobs.writing(reference)));
    }

    static int[] pixels(Path png) throws IOException {
        BufferedImage image = ImageIO.read(png.toFile());
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    @Test
    void trainingWritesModelReportAndFullDepthImage() throws IOException {
        assertTrue(Files.size(model) > 100);
        assertTrue(Files.exists(Path.of(model + ".json")));
        assertTrue(training.err().contains("accuracy alone hides the class imbalance"), training.err());
        // No temporary ARFF is left beside the model.
        try (Stream<Path> files = Files.list(shared)) {
            assertEquals(List.of(), files.filter(p -> p.getFileName().toString().contains(".arff")).toList());
        }
        // The training image is the full-depth render: equal to Sunflow's aa 2 2.
        Path stock = folder.resolve("stock.png");
        JobRun.of(GLASS.withImage(Jobs.image(48, 36, 2, 2).withFilter("gaussian")).withOutputs(Jobs.writing(stock)))
            .result();
        assertArrayEquals(pixels(stock), pixels(reference));
    }

    @Test
    void learnedRenderTakesFewerSamplesAndStaysCloseToFullDepth() throws IOException {
        JobRun compiled = JobRun.of(GLASS.withImage(SMALL).withPolicy(new PolicyChoice.Learned(model, null, null))
            .withOutputs(new Outputs(folder.resolve("compiled.png"), folder.resolve("h.png"), reference, null, null)));
        assertTrue(compiled.session().model().contains("compiled J48"), compiled.session().model());
        double samples = compiled.session().gridSamplesPerPixel();
        double psnr = compiled.error().psnr();
        double fullSamples = training.session().gridSamplesPerPixel();
        assertTrue(samples < 0.8 * fullSamples, "learned " + samples + " vs full " + fullSamples);
        // Measured 40+ dB on this scene; a policy refining at random would fall well below 30.
        assertTrue(psnr > 33, "PSNR " + psnr);
        assertTrue(Files.size(folder.resolve("h.png")) > 0);

        JobRun weka = JobRun.of(GLASS.withImage(SMALL).withPolicy(new PolicyChoice.Learned(model, null, Backend.WEKA))
            .withOutputs(Jobs.writing(folder.resolve("weka.png"))));
        assertEquals(samples, weka.session().gridSamplesPerPixel());
        assertArrayEquals(pixels(folder.resolve("compiled.png")), pixels(folder.resolve("weka.png")),
            "compiled and Weka back ends must give the same image");
    }

    @Test
    void contrastPolicyEqualsStockAndOracleIsCheaperThanFull() throws IOException {
        Path stock = folder.resolve("stock.png");
        Path lass = folder.resolve("lass.png");
        JobRun.of(EDGES.withImage(SMALL).withOutputs(Jobs.writing(stock))).result();
        JobRun r = JobRun.of(EDGES.withImage(SMALL).withPolicy(Jobs.policy(Policies.CONTRAST))
            .withOutputs(Jobs.writing(lass).withReference(stock)));
        assertArrayEquals(pixels(stock), pixels(lass));
        assertEquals(Double.POSITIVE_INFINITY, r.error().psnr());
        JobRun oracle = JobRun.of(GLASS.withImage(SMALL).withPolicy(Jobs.policy(Policies.ORACLE))
            .withLabels(LabelSettings.DEFAULT.withThreshold(0.02)).withOutputs(Outputs.NONE.withReference(reference)));
        assertTrue(oracle.session().gridSamplesPerPixel() < training.session().gridSamplesPerPixel());
        assertTrue(oracle.session().oracleLookAheadSamples() > 0, oracle.session().toString());
    }
}
