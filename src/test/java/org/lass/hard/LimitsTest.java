package org.lass.hard;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.lass.testkit.Args.concat;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.lass.cli.CliRun;

/**
 * Degenerate images and settings at their limits: tiny and odd resolutions, the lowest and highest
 * anti-aliasing depths, label thresholds and cutoffs of 0 and 1, several samples per point. Each
 * must render (or train) without error, and lass's full and contrast policies must still give
 * Sunflow's bytes.
 */
@Timeout(value = 60, unit = TimeUnit.SECONDS)
class LimitsTest {
    static final Path HAIR = Hard.scene("thin_hair.sc");
    static final Path GLASS = Hard.scene("deep_glass.sc");
    static final Path HDR = Hard.scene("hdr.sc");

    @TempDir
    static Path shared;
    /** One model for every learned render here: thin_hair.sc at its own 48x36, aa 0 2. */
    static Path model;
    static CliRun training;

    @TempDir
    Path folder;

    @BeforeAll
    static void trainModel() {
        model = shared.resolve("hair.model");
        training = Hard.render(HAIR, "--train", model.toString(), "--features", "extended", "--threshold",
            Hard.THRESHOLD, "--folds", "3", "--no-select", "-o", shared.resolve("hair-full.png").toString());
    }

    private Path png(String name) {
        return folder.resolve(name + ".png");
    }

    private void assertSameImage(Path expected, Path actual, String what) throws IOException {
        assertArrayEquals(Files.readAllBytes(expected), Files.readAllBytes(actual), what);
    }

    private static void assertSize(Path png, int width, int height) throws IOException {
        BufferedImage image = ImageIO.read(png.toFile());
        assertEquals(width, image.getWidth());
        assertEquals(height, image.getHeight());
    }

    @ParameterizedTest(name = "{0}x{1} bucket {2}")
    @CsvSource({"1, 1, 32", "3, 2, 32", "1, 23, 32", "23, 1, 32", "37, 29, 16", "33, 17, 32"})
    void tinyAndOddResolutions(int width, int height, int bucket) throws IOException {
        String[] size = {"-resolution", "" + width, "" + height, "-bucket", "" + bucket, "hilbert"};
        for (Path scene : new Path[] {HAIR, Hard.scene("nonfinite.java")}) {
            String what = scene.getFileName() + " at " + width + "x" + height;
            Hard.render(scene, concat(size, "-sampler", "bucket", "-aa", "2", "2", "-o",
                png("stock").toString())).ok();
            Hard.render(scene, concat(size, "--policy", "full", "-aa", "0", "2", "-o",
                png("full").toString())).ok();
            assertSameImage(png("stock"), png("full"), what + ": full against stock aa 2 2");
            assertSize(png("full"), width, height);
            Hard.render(scene, concat(size, "-aa", "0", "2", "-o", png("stock02").toString())).ok();
            Hard.render(scene, concat(size, "--policy", "contrast", "-aa", "0", "2", "-o",
                png("contrast").toString())).ok();
            assertSameImage(png("stock02"), png("contrast"), what + ": contrast against stock aa 0 2");
            Hard.render(scene, concat(size, "--policy", "oracle", "--threshold", "0.05", "-o",
                png("oracle").toString())).ok();
            assertSize(png("oracle"), width, height);
        }
        Hard.render(HAIR, concat(size, "--adaptive", model.toString(), "-o", png("learned").toString())).ok();
        assertSize(png("learned"), width, height);
        Path tiny = folder.resolve("tiny.model");
        CliRun train = Hard.render(HAIR, concat(size, "--train", tiny.toString(), "--folds", "3",
            "--no-select")).ok();
        assertTrue(train.session().trainingDump().instances() > 0, train.out());
        assertTrue(Files.size(tiny) > 0);
    }

    @ParameterizedTest(name = "aa {0} {1} at {2}x{3}")
    @CsvSource({"-4, -4, 48, 36", "-4, 0, 48, 36", "-4, 1, 48, 36", "-4, 5, 4, 3", "5, 5, 4, 3", "0, 5, 4, 3",
        "3, 5, 5, 4"})
    void lowestAndHighestDepths(int min, int max, int width, int height) throws IOException {
        String[] size = {"-resolution", "" + width, "" + height};
        for (Path scene : new Path[] {HAIR, GLASS}) {
            String what = scene.getFileName() + " aa " + min + " " + max;
            Hard.render(scene, concat(size, "-sampler", "bucket", "-aa", "" + min, "" + max, "-o",
                png("stock").toString())).ok();
            Hard.render(scene, concat(size, "--policy", "contrast", "-aa", "" + min, "" + max, "-o",
                png("contrast").toString())).ok();
            assertSameImage(png("stock"), png("contrast"), what + ": contrast against stock");
            Hard.render(scene, concat(size, "-sampler", "bucket", "-aa", "" + max, "" + max, "-o",
                png("stockMax").toString())).ok();
            Hard.render(scene, concat(size, "--policy", "full", "-aa", "" + min, "" + max, "-o",
                png("full").toString())).ok();
            assertSameImage(png("stockMax"), png("full"), what + ": full against stock aa max max");
            Hard.render(scene, concat(size, "--policy", "oracle", "-aa", "" + min, "" + max)).ok();
        }
        if (max > min && max >= 1) {
            CliRun train = Hard.render(GLASS, concat(size, "-aa", "" + min, "" + max, "--train",
                folder.resolve("m.model").toString(), "--folds", "3", "--no-select")).ok();
            Hard.render(GLASS, concat(size, "-aa", "" + min, "" + max, "--adaptive",
                folder.resolve("m.model").toString())).ok();
            assertTrue(train.session().trainingDump().instances() > 0);
        }
    }

    @Test
    void labelThresholdsZeroAndOne() throws IOException {
        double zero = Hard.render(HAIR, "--policy", "oracle", "--threshold", "0", "--reference",
            shared.resolve("hair-full.png").toString()).ok().session().gridSamplesPerPixel();
        CliRun atZero = Hard.render(HAIR, "--policy", "oracle", "--threshold", "0", "--reference",
            shared.resolve("hair-full.png").toString()).ok();
        double middle = Hard.render(HAIR, "--policy", "oracle", "--threshold", "0.05").ok().session().gridSamplesPerPixel();
        double one = Hard.render(HAIR, "--policy", "oracle", "--threshold", "1").ok().session().gridSamplesPerPixel();
        double full = training.ok().session().gridSamplesPerPixel();
        assertTrue(full >= zero && zero >= middle && middle >= one, full + " >= " + zero + " >= " + middle + " >= " + one);
        // At T = 0 the oracle refines every node whose samples differ at all: no visible error is left.
        assertEquals(0, atZero.error().visibleErrorPixels(), atZero.out());
        assertTrue(atZero.error().psnr() >= 50, atZero.out());

        for (String threshold : new String[] {"0", "1"}) {
            Path m = folder.resolve("t" + threshold + ".model");
            CliRun train = Hard.render(HAIR, "--train", m.toString(), "--threshold", threshold, "--folds", "3",
                "--no-select").ok();
            assertTrue(train.session().trainingDump().instances() > 0);
            CliRun learned = Hard.render(HAIR, "--adaptive", m.toString(), "-o", png("t" + threshold).toString()).ok();
            assertTrue(learned.session().gridSamplesPerPixel() <= full);
        }
    }

    @Test
    void cutoffsZeroAndOne() throws IOException {
        CliRun zero = Hard.render(HAIR, "--adaptive", model.toString(), "--cutoff", "0", "-o", png("c0").toString()).ok();
        CliRun half = Hard.render(HAIR, "--adaptive", model.toString(), "--cutoff", "0.5").ok();
        CliRun one = Hard.render(HAIR, "--adaptive", model.toString(), "--cutoff", "1").ok();
        // Every probability is >= 0: cutoff 0 refines every node, which is the full render.
        assertSameImage(shared.resolve("hair-full.png"), png("c0"), "cutoff 0 is full");
        double full = training.ok().session().gridSamplesPerPixel();
        assertEquals(full, zero.session().gridSamplesPerPixel());
        double s5 = half.session().gridSamplesPerPixel();
        double s1 = one.session().gridSamplesPerPixel();
        assertTrue(full >= s5 && s5 >= s1, full + " >= " + s5 + " >= " + s1);
        // The Weka and compiled back ends decide alike: the same image and the same samples.
        for (String cutoff : new String[] {"0.5", "1"}) {
            CliRun weka = Hard.render(HAIR, "--adaptive", model.toString(), "--cutoff", cutoff, "--backend", "weka",
                "-o", png("weka" + cutoff).toString()).ok();
            CliRun compiled = Hard.render(HAIR, "--adaptive", model.toString(), "--cutoff", cutoff, "--backend",
                "compiled", "-o", png("compiled" + cutoff).toString()).ok();
            assertTrue(compiled.session().model().startsWith("compiled"), compiled.session().model());
            assertSameImage(png("weka" + cutoff), png("compiled" + cutoff), "weka against compiled at cutoff " + cutoff);
            double wekaSamples = weka.session().gridSamplesPerPixel();
            assertEquals(wekaSamples, compiled.session().gridSamplesPerPixel());
            assertEquals(cutoff.equals("1") ? s1 : s5, wekaSamples, "the default back end decides as Weka does");
        }
    }

    @Test
    void severalSamplesPerPointAndJitter() throws IOException {
        assertTrue(Hard.load(HDR).settings().jitter(), "hdr.sc is the jittered scene of the suite");
        for (Path scene : new Path[] {HDR, HAIR}) {
            Hard.render(scene, "-samples", "4", "-sampler", "bucket", "-aa", "2", "2", "-o", png("stock").toString()).ok();
            Hard.render(scene, "-samples", "4", "--policy", "full", "-aa", "0", "2", "-o", png("full").toString()).ok();
            assertSameImage(png("stock"), png("full"), scene.getFileName() + " -samples 4 full");
            Hard.render(scene, "-samples", "4", "-o", png("stock02").toString()).ok();
            Hard.render(scene, "-samples", "4", "--policy", "contrast", "-o", png("contrast").toString()).ok();
            assertSameImage(png("stock02"), png("contrast"), scene.getFileName() + " -samples 4 contrast");
        }
        // The model was trained at one sample per point; it still applies (only colours differ).
        CliRun learned = Hard.render(HAIR, "-samples", "3", "--adaptive", model.toString()).ok();
        assertTrue(learned.session().gridSamplesPerPixel() > 0);
        CliRun train = Hard.render(HDR, "-samples", "2", "--train", folder.resolve("s.model").toString(),
            "--features", "extended", "--folds", "3", "--no-select", "--arff", folder.resolve("s.arff").toString()).ok();
        assertTrue(train.session().trainingDump().instances() > 0);
        for (String line : Files.readAllLines(folder.resolve("s.arff"))) {
            assertTrue(!line.contains("NaN") && !line.contains("Infinity") && !line.contains("?"), line);
        }
    }

    /**
     * Sunflow's irradiance cache is filled in render order: on one thread the order is fixed, so
     * renders repeat and lass's contrast policy (same visiting order as Sunflow's sampler) gives
     * Sunflow's bytes. With two threads the image depends on bucket timing (not asserted: it is
     * Sunflow's behaviour and only usually differs), and full at {@code -aa 0 D} samples in another
     * order than stock at {@code -aa D D}, so those two differ too.
     */
    @Test
    void irradianceCacheRepeatsOnOneThread() throws IOException {
        Path scene = Hard.scene("irr_cache.sc");
        Hard.render(scene, "-threads", "1", "-o", png("a").toString()).ok();
        Hard.render(scene, "-threads", "1", "-o", png("b").toString()).ok();
        assertSameImage(png("a"), png("b"), "stock on one thread");
        CliRun contrast = Hard.render(scene, "-threads", "1", "--policy", "contrast", "-o", png("c").toString()).ok();
        assertSameImage(png("a"), png("c"), "contrast against stock on one thread");
        assertFalse(contrast.err().contains("irradiance cache"), contrast.err());
        CliRun oracle = Hard.render(scene, "-threads", "1", "--policy", "oracle", "-o", png("d").toString()).ok();
        assertTrue(oracle.err().contains("warning: ") && oracle.err().contains("irr_cache.sc uses an order-dependent"
            + " shading cache (irradiance cache)"), oracle.err());
        assertTrue(oracle.session().inexactOracle() && oracle.session().oracleLookAheadSamples() > 0, oracle.out());
        Hard.render(scene, "-threads", "1", "--policy", "oracle", "-o", png("e").toString()).ok();
        assertSameImage(png("d"), png("e"), "oracle on one thread");
    }

    @Test
    void threadCountZeroMeansOnePerCoreAndChangesNothing() throws IOException {
        Hard.render(GLASS, "--policy", "oracle", "-threads", "0", "-o", png("t0").toString()).ok();
        Hard.render(GLASS, "--policy", "oracle", "-threads", "1", "-o", png("t1").toString()).ok();
        assertSameImage(png("t1"), png("t0"), "threads 0 and 1");
    }
}
