package org.lass.hard;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.lass.image.ImageBuffer;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.LoadedScene;
import org.lass.scene.SceneLoader;
import org.lass.cli.CliRun;
import org.lass.testkit.ProjectDir;

/** The hard scenes and what their tests share: in-process CLI runs, PNG pixels, summary figures. */
final class Hard {
    static final Path PROJECT = ProjectDir.path();
    static final Path SCENES = PROJECT.resolve("scenes/hard");
    static final Path BROKEN = PROJECT.resolve("src/test/resources/scenes");
    /** Label threshold of every oracle render and trained model of the hard suite. */
    static final String THRESHOLD = "0.05";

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

    /** Exit code, standard output and standard error of one in-process run. */
    static CliRun cli(String... args) {
        return CliRun.of(args);
    }

    /** {@code lass render SCENE ARGS... -v 0}. */
    static CliRun render(Path scene, String... args) {
        return cli(Stream.concat(Stream.of("render", scene.toString()), Stream.concat(Stream.of(args), Stream.of("-v", "0")))
            .toArray(String[]::new));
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
