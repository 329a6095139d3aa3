package org.lass.hard;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.lass.features.FeatureSet;
import org.lass.image.ImageBuffer;
import org.lass.render.ImageSettings;
import org.lass.render.LabelSettings;
import org.lass.render.Outputs;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.render.TrainingSettings;
import org.lass.sampling.Policies;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.LoadedScene;
import org.lass.scene.SceneLoader;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.testkit.ProjectDir;
import org.lass.training.RenderDefaults;

/** The hard scenes and what their tests share: typed jobs run in this JVM, PNG pixels, images. */
final class Hard {
    static final Path PROJECT = ProjectDir.path();
    static final Path SCENES = PROJECT.resolve("scenes/hard");
    static final Path BROKEN = PROJECT.resolve("src/test/resources/scenes");
    /** Label threshold of every oracle render and trained model of the hard suite. */
    static final double THRESHOLD = 0.05;
    /** The scene's own image settings, Sunflow's log off. */
    static final ImageSettings OWN = Jobs.quiet();
    /** Sunflow's own bucket sampler, named ({@code -sampler bucket}). */
    static final ImageSettings STOCK = OWN.withSampler("bucket");

    private Hard() {
    }

    /**
     * A hard scene and the error bounds its oracle and learned renders must keep against the full
     * render. Renders are deterministic, so the measured figures (docs/robustness.md) are the same
     * on every machine; each bound leaves a margin beyond the measured value.
     *
     * @param oracleMinPsnr lowest accepted PSNR of the oracle (T = 0.05) against full, in dB
     * @param learnedMinPsnr lowest accepted PSNR of the learned policy (its own model, cutoff 0.5)
     * @param maxVisibleShare largest accepted share of pixels with a visible error, either policy
     */
    record Scene(String file, double oracleMinPsnr, double learnedMinPsnr, double maxVisibleShare) {
        Path path() {
            return SCENES.resolve(file);
        }

        String name() {
            return file.substring(0, file.lastIndexOf('.'));
        }

        @Override
        public String toString() {
            return file;
        }
    }

    static Path scene(String file) {
        return SCENES.resolve(file);
    }

    /** {@code scene} with its own settings and Sunflow's log off; Sunflow's own sampler, nothing written. */
    static RenderJob job(Path scene) {
        return RenderJob.of(scene).withImage(OWN);
    }

    /** Renders {@code job} in this JVM (a failure is the exception the job throws). */
    static JobRun render(RenderJob job) {
        return JobRun.of(job);
    }

    /** The oracle at label threshold {@code t} ({@code --policy oracle --threshold T}). */
    static RenderJob oracle(RenderJob job, double t) {
        return job.withPolicy(Jobs.policy(Policies.ORACLE)).withLabels(LabelSettings.DEFAULT.withThreshold(t));
    }

    /** A model's learned policy at its own cutoff ({@code --adaptive MODEL}). */
    static PolicyChoice learned(Path model) {
        return new PolicyChoice.Learned(model, null, null);
    }

    /**
     * A training render writing {@code model} ({@code --train MODEL --folds 3 --no-select}), with
     * {@code features} (null: the default) and the ARFF kept at {@code arff} (null: not kept).
     */
    static RenderJob train(RenderJob job, Path model, FeatureSet features, Path arff) {
        return job.withPolicy(new PolicyChoice.Train(model, null)).withTraining(new TrainingSettings(null, 3,
            RenderDefaults.SEED, RenderDefaults.BALANCE, null, false, null, features))
            .withOutputs(new Outputs(job.outputs().image(), null, null, null, arff));
    }

    /** The job writing its image to {@code png} ({@code -o PNG}), its other outputs kept. */
    static RenderJob writing(RenderJob job, Path png) {
        return job.withOutputs(job.outputs().withImage(png));
    }

    static int[] pixels(Path png) throws IOException {
        BufferedImage image = ImageIO.read(png.toFile());
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    static List<Path> filesIn(Path folder) throws IOException {
        try (Stream<Path> files = Files.list(folder)) {
            return files.sorted().toList();
        }
    }

    static LoadedScene load(Path file) {
        return SceneLoader.load(file);
    }

    /** The captured pixels as a linear image (colour and alpha as Sunflow handed them over). */
    static ImageBuffer image(CapturingDisplay display) {
        ImageBuffer b = ImageBuffer.linear(display.width(), display.height());
        float[] rgb = display.rgbPixels();
        float[] alpha = display.alphaPixels();
        for (int y = 0, p = 0; y < display.height(); y++) {
            for (int x = 0; x < display.width(); x++, p++) {
                b.setRgb(x, y, rgb[3 * p], rgb[3 * p + 1], rgb[3 * p + 2]);
                b.setAlpha(x, y, alpha[p]);
            }
        }
        return b;
    }

    /**
     * Copies of two images with every pixel that is non-finite in either set to black in both, so
     * that an error measure sees only the pixels both renders could compute.
     */
    static ImageBuffer[] finiteOnly(ImageBuffer a, ImageBuffer b) {
        ImageBuffer ca = ImageBuffer.linear(a.width(), a.height());
        ImageBuffer cb = ImageBuffer.linear(a.width(), a.height());
        for (int y = 0; y < a.height(); y++) {
            for (int x = 0; x < a.width(); x++) {
                if (a.isFinite(x, y) && b.isFinite(x, y)) {
                    ca.setRgb(x, y, a.rgb(x, y, 0), a.rgb(x, y, 1), a.rgb(x, y, 2));
                    cb.setRgb(x, y, b.rgb(x, y, 0), b.rgb(x, y, 1), b.rgb(x, y, 2));
                }
            }
        }
        return new ImageBuffer[] {ca, cb};
    }
}
