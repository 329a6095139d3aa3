package org.lass.hard;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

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
import org.lass.features.FeatureSet;
import org.lass.render.Backend;
import org.lass.render.ImageSettings;
import org.lass.render.LabelSettings;
import org.lass.render.Outputs;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.sampling.Policies;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;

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
    static JobRun training;

    @TempDir
    Path folder;

    @BeforeAll
    static void trainModel() {
        model = shared.resolve("hair.model");
        training = Hard.render(Hard.train(Hard.job(HAIR).withLabels(LabelSettings.DEFAULT.withThreshold(Hard.THRESHOLD))
            .withOutputs(Jobs.writing(shared.resolve("hair-full.png"))), model, FeatureSet.EXTENDED, null));
    }

    private Path png(String name) {
        return folder.resolve(name + ".png");
    }

    /** {@code scene} at {@code image}'s settings with {@code policy}, writing {@code png} (null: nothing). */
    private static JobRun render(Path scene, ImageSettings image, PolicyChoice policy, Path png) {
        RenderJob job = Hard.job(scene).withImage(image).withPolicy(policy);
        return Hard.render(png == null ? job : Hard.writing(job, png));
    }

    private static PolicyChoice policy(Policies p) {
        return Jobs.policy(p);
    }

    private static final PolicyChoice STOCK = new PolicyChoice.Stock();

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
        ImageSettings size = Hard.OWN.withResolution(width, height).withBucket(bucket, "hilbert");
        for (Path scene : new Path[] {HAIR, Hard.scene("nonfinite.java")}) {
            String what = scene.getFileName() + " at " + width + "x" + height;
            render(scene, size.withSampler("bucket").withAntiAliasing(2, 2), STOCK, png("stock"));
            render(scene, size.withAntiAliasing(0, 2), policy(Policies.FULL), png("full"));
            assertSameImage(png("stock"), png("full"), what + ": full against stock aa 2 2");
            assertSize(png("full"), width, height);
            render(scene, size.withAntiAliasing(0, 2), STOCK, png("stock02"));
            render(scene, size.withAntiAliasing(0, 2), policy(Policies.CONTRAST), png("contrast"));
            assertSameImage(png("stock02"), png("contrast"), what + ": contrast against stock aa 0 2");
            Hard.render(Hard.writing(Hard.oracle(Hard.job(scene).withImage(size), 0.05), png("oracle")));
            assertSize(png("oracle"), width, height);
        }
        render(HAIR, size, Hard.learned(model), png("learned"));
        assertSize(png("learned"), width, height);
        Path tiny = folder.resolve("tiny.model");
        JobRun train = Hard.render(Hard.train(Hard.job(HAIR).withImage(size), tiny, null, null));
        assertTrue(train.session().trainingDump().instances() > 0, train.result().toString());
        assertTrue(Files.size(tiny) > 0);
    }

    @ParameterizedTest(name = "aa {0} {1} at {2}x{3}")
    @CsvSource({"-4, -4, 48, 36", "-4, 0, 48, 36", "-4, 1, 48, 36", "-4, 5, 4, 3", "5, 5, 4, 3", "0, 5, 4, 3",
        "3, 5, 5, 4"})
    void lowestAndHighestDepths(int min, int max, int width, int height) throws IOException {
        ImageSettings size = Hard.OWN.withResolution(width, height);
        for (Path scene : new Path[] {HAIR, GLASS}) {
            String what = scene.getFileName() + " aa " + min + " " + max;
            render(scene, size.withSampler("bucket").withAntiAliasing(min, max), STOCK, png("stock"));
            render(scene, size.withAntiAliasing(min, max), policy(Policies.CONTRAST), png("contrast"));
            assertSameImage(png("stock"), png("contrast"), what + ": contrast against stock");
            render(scene, size.withSampler("bucket").withAntiAliasing(max, max), STOCK, png("stockMax"));
            render(scene, size.withAntiAliasing(min, max), policy(Policies.FULL), png("full"));
            assertSameImage(png("stockMax"), png("full"), what + ": full against stock aa max max");
            render(scene, size.withAntiAliasing(min, max), policy(Policies.ORACLE), null);
        }
        if (max > min && max >= 1) {
            RenderJob glass = Hard.job(GLASS).withImage(size.withAntiAliasing(min, max));
            JobRun train = Hard.render(Hard.train(glass, folder.resolve("m.model"), null, null));
            Hard.render(glass.withPolicy(Hard.learned(folder.resolve("m.model"))));
            assertTrue(train.session().trainingDump().instances() > 0);
        }
    }

    @Test
    void labelThresholdsZeroAndOne() throws IOException {
        RenderJob hair = Hard.job(HAIR);
        RenderJob atZeroJob = Hard.oracle(hair, 0).withOutputs(Outputs.NONE.withReference(shared.resolve("hair-full.png")));
        double zero = Hard.render(atZeroJob).session().gridSamplesPerPixel();
        JobRun atZero = Hard.render(atZeroJob);
        double middle = Hard.render(Hard.oracle(hair, 0.05)).session().gridSamplesPerPixel();
        double one = Hard.render(Hard.oracle(hair, 1)).session().gridSamplesPerPixel();
        double full = training.session().gridSamplesPerPixel();
        assertTrue(full >= zero && zero >= middle && middle >= one, full + " >= " + zero + " >= " + middle + " >= " + one);
        // At T = 0 the oracle refines every node whose samples differ at all: no visible error is left.
        assertEquals(0, atZero.error().visibleErrorPixels(), atZero.error().toString());
        assertTrue(atZero.error().psnr() >= 50, atZero.error().toString());

        for (double threshold : new double[] {0, 1}) {
            Path m = folder.resolve("t" + threshold + ".model");
            JobRun train = Hard.render(Hard.train(hair.withLabels(LabelSettings.DEFAULT.withThreshold(threshold)), m,
                null, null));
            assertTrue(train.session().trainingDump().instances() > 0);
            JobRun learned = render(HAIR, Hard.OWN, Hard.learned(m), png("t" + threshold));
            assertTrue(learned.session().gridSamplesPerPixel() <= full);
        }
    }

    @Test
    void cutoffsZeroAndOne() throws IOException {
        JobRun zero = render(HAIR, Hard.OWN, new PolicyChoice.Learned(model, 0.0, null), png("c0"));
        JobRun half = render(HAIR, Hard.OWN, new PolicyChoice.Learned(model, 0.5, null), null);
        JobRun one = render(HAIR, Hard.OWN, new PolicyChoice.Learned(model, 1.0, null), null);
        // Every probability is >= 0: cutoff 0 refines every node, which is the full render.
        assertSameImage(shared.resolve("hair-full.png"), png("c0"), "cutoff 0 is full");
        double full = training.session().gridSamplesPerPixel();
        assertEquals(full, zero.session().gridSamplesPerPixel());
        double s5 = half.session().gridSamplesPerPixel();
        double s1 = one.session().gridSamplesPerPixel();
        assertTrue(full >= s5 && s5 >= s1, full + " >= " + s5 + " >= " + s1);
        // The Weka and compiled back ends decide alike: the same image and the same samples.
        for (double cutoff : new double[] {0.5, 1}) {
            JobRun weka = render(HAIR, Hard.OWN, new PolicyChoice.Learned(model, cutoff, Backend.WEKA),
                png("weka" + cutoff));
            JobRun compiled = render(HAIR, Hard.OWN, new PolicyChoice.Learned(model, cutoff, Backend.COMPILED),
                png("compiled" + cutoff));
            assertTrue(compiled.session().model().startsWith("compiled"), compiled.session().model());
            assertSameImage(png("weka" + cutoff), png("compiled" + cutoff), "weka against compiled at cutoff " + cutoff);
            double wekaSamples = weka.session().gridSamplesPerPixel();
            assertEquals(wekaSamples, compiled.session().gridSamplesPerPixel());
            assertEquals(cutoff == 1 ? s1 : s5, wekaSamples, "the default back end decides as Weka does");
        }
    }

    @Test
    void severalSamplesPerPointAndJitter() throws IOException {
        assertTrue(Hard.load(HDR).settings().jitter(), "hdr.sc is the jittered scene of the suite");
        ImageSettings four = Jobs.withSamples(Hard.OWN, 4);
        for (Path scene : new Path[] {HDR, HAIR}) {
            render(scene, four.withSampler("bucket").withAntiAliasing(2, 2), STOCK, png("stock"));
            render(scene, four.withAntiAliasing(0, 2), policy(Policies.FULL), png("full"));
            assertSameImage(png("stock"), png("full"), scene.getFileName() + " -samples 4 full");
            render(scene, four, STOCK, png("stock02"));
            render(scene, four, policy(Policies.CONTRAST), png("contrast"));
            assertSameImage(png("stock02"), png("contrast"), scene.getFileName() + " -samples 4 contrast");
        }
        // The model was trained at one sample per point; it still applies (only colours differ).
        JobRun learned = render(HAIR, Jobs.withSamples(Hard.OWN, 3), Hard.learned(model), null);
        assertTrue(learned.session().gridSamplesPerPixel() > 0);
        JobRun train = Hard.render(Hard.train(Hard.job(HDR).withImage(Jobs.withSamples(Hard.OWN, 2)),
            folder.resolve("s.model"), FeatureSet.EXTENDED, folder.resolve("s.arff")));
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
        ImageSettings one = Hard.OWN.withThreads(1);
        render(scene, one, STOCK, png("a"));
        render(scene, one, STOCK, png("b"));
        assertSameImage(png("a"), png("b"), "stock on one thread");
        JobRun contrast = render(scene, one, policy(Policies.CONTRAST), png("c"));
        assertSameImage(png("a"), png("c"), "contrast against stock on one thread");
        assertFalse(contrast.err().contains("irradiance cache"), contrast.err());
        JobRun oracle = render(scene, one, policy(Policies.ORACLE), png("d"));
        assertTrue(oracle.err().contains("warning: ") && oracle.err().contains("irr_cache.sc uses an order-dependent"
            + " shading cache (irradiance cache)"), oracle.err());
        assertTrue(oracle.session().inexactOracle() && oracle.session().oracleLookAheadSamples() > 0,
            oracle.session().toString());
        render(scene, one, policy(Policies.ORACLE), png("e"));
        assertSameImage(png("d"), png("e"), "oracle on one thread");
    }

    @Test
    void threadCountZeroMeansOnePerCoreAndChangesNothing() throws IOException {
        render(GLASS, Hard.OWN.withThreads(0), policy(Policies.ORACLE), png("t0"));
        render(GLASS, Hard.OWN.withThreads(1), policy(Policies.ORACLE), png("t1"));
        assertSameImage(png("t1"), png("t0"), "threads 0 and 1");
    }
}
