package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.lass.learning.LearnPatches;
import org.lass.sampling.Patch;
import org.lass.sampling.Policies;
import org.lass.sampling.SamplerSettings;
import org.lass.testkit.ProjectDir;
import org.sunflow.core.Options;

/**
 * One scene (glossy spheres under a small area light, a textured floor, objects against empty
 * space) under each image and camera setting users write, through the typed job. For every cell:
 * lass's contrast policy gives the bytes of Sunflow's own sampler, lass's full depth those of
 * Sunflow's {@code aa D D}, and {@code --learn}'s patches the full-depth render's pixels. For the
 * cells marked, {@code --quality}'s 90% interval is checked against the PSNR the image measures
 * against full depth ({@link #qualityIntervalsHoldOftenEnough}).
 */
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class FeatureMatrixTest {
    private static final PrintStream NOWHERE = new PrintStream(PrintStream.nullOutputStream());
    private static final int W = 96;
    private static final int H = 64;
    private static final String PINHOLE = "type pinhole eye 0 -5 2 target 0 0 0.5 up 0 0 1 fov 40 aspect 1.5";
    private static final String THIN_LENS = "type thinlens eye 0 -5 2 target 0 0 0.5 up 0 0 1 fov 40 aspect 1.5"
        + " fdist 5.2 lensr 0.15";
    /** What a cell's --quality render asked for, claimed and measured. */
    private static final List<QualitySeen> QUALITY = new ArrayList<>();

    @TempDir
    static Path folder;

    /**
     * One setting of the matrix.
     *
     * @param image the image block's settings after the resolution (aa, samples, filter, jitter)
     * @param camera the camera block's body
     * @param bucket bucket size and order as {@code -bucket} takes them, or null for the default
     * @param quality whether the cell also renders {@code --quality}
     */
    record Cell(String name, int aaMin, int aaMax, String image, String camera, String bucket, boolean quality) {
        @Override
        public String toString() {
            return name;
        }
    }

    record QualitySeen(String cell, double measured, double lower, double upper) {
        boolean holds() {
            return measured >= lower && measured <= upper;
        }

        /** How far outside the interval the measured PSNR lies, dB (0 inside). */
        double outside() {
            return Math.max(0, Math.max(lower - measured, measured - upper));
        }
    }

    static Stream<Cell> cells() {
        return Stream.of(
            new Cell("pinhole, samples 1", 0, 2, "aa 0 2 filter gaussian", PINHOLE, null, true),
            new Cell("pinhole, samples 2", 0, 2, "aa 0 2 samples 2 filter gaussian", PINHOLE, null, true),
            new Cell("pinhole, samples 4", 0, 2, "aa 0 2 samples 4 filter gaussian", PINHOLE, null, true),
            new Cell("thin lens, samples 1", 0, 2, "aa 0 2 filter gaussian", THIN_LENS, null, true),
            new Cell("thin lens, samples 2", 0, 2, "aa 0 2 samples 2 filter mitchell", THIN_LENS, null, true),
            new Cell("thin lens, samples 4", 0, 2, "aa 0 2 samples 4 filter gaussian", THIN_LENS, null, true),
            new Cell("jitter, mitchell", 0, 2, "aa 0 2 filter mitchell jitter true", PINHOLE, null, true),
            new Cell("jitter, thin lens, samples 2", 0, 2, "aa 0 2 samples 2 filter triangle jitter true", THIN_LENS,
                null, true),
            new Cell("box", 0, 2, "aa 0 2 filter box", PINHOLE, null, false),
            new Cell("triangle", 0, 2, "aa 0 2 filter triangle", PINHOLE, null, true),
            new Cell("catmull-rom", 0, 2, "aa 0 2 filter catmull-rom", PINHOLE, null, false),
            new Cell("blackman-harris", 0, 2, "aa 0 2 filter blackman-harris", PINHOLE, null, true),
            new Cell("sinc", 0, 2, "aa 0 2 filter sinc", PINHOLE, null, false),
            new Cell("lanczos", 0, 2, "aa 0 2 filter lanczos", PINHOLE, null, false),
            new Cell("bspline", 0, 2, "aa 0 2 filter bspline", PINHOLE, null, false),
            new Cell("aa -1 1 (negative minimum)", -1, 1, "aa -1 1 filter gaussian", PINHOLE, null, true),
            new Cell("aa 1 3 (positive minimum)", 1, 3, "aa 1 3 filter gaussian", PINHOLE, null, false),
            new Cell("bucket 16 row, samples 2", 0, 2, "aa 0 2 samples 2 filter gaussian", PINHOLE, "16 row", false),
            new Cell("bucket 48 spiral", 0, 2, "aa 0 2 filter gaussian", THIN_LENS, "48 spiral", false),
            new Cell("bucket 32 random", 0, 2, "aa 0 2 filter gaussian", PINHOLE, "32 random", false));
    }

    @BeforeAll
    static void writeTheSet() throws IOException {
        Files.copy(ProjectDir.resolve("scenes/textures/checker.png"), folder.resolve("checker.png"));
        Files.writeString(folder.resolve("set.sc"), """
            trace-depths { diff 1 refl 2 refr 2 }
            light {
              type meshlight
              name lamp
              emit 1 0.95 0.9
              radiance 12
              samples 4
              points 4
                -0.4 -0.4 3.2
                 0.4 -0.4 3.2
                 0.4  0.4 3.2
                -0.4  0.4 3.2
              triangles 2
                0 2 1
                0 3 2
            }
            shader { name floor type diffuse texture "checker.png" }
            shader { name gloss type phong diff 0.2 0.25 0.6 spec 0.9 0.9 0.9 300 samples 2 }
            shader { name brushed type ward diff 0.6 0.3 0.2 spec 0.5 0.5 0.5 rough 0.08 0.08 samples 2 }
            shader { name matte type diffuse diff 0.7 0.7 0.65 }
            object { shader floor type generic-mesh name ground points 4 -5 -5 0 5 -5 0 5 5 0 -5 5 0
              triangles 2 0 1 2 0 2 3 normals none uvs vertex 0 0 10 0 10 10 0 10 }
            object { shader gloss type sphere name s1 c -0.9 0 0.6 r 0.6 }
            object { shader brushed type sphere name s2 c 0.7 0.3 0.5 r 0.5 }
            object { shader matte type sphere name s3 c 0.1 -1.0 0.25 r 0.25 }
            """);
    }

    @AfterAll
    static void report() {
        QUALITY.forEach(q -> System.out.printf("quality cell %-32s measured %.2f dB, interval %.2f to %.2f%n", q.cell(),
            q.measured(), q.lower(), q.upper()));
    }

    private static Path scene(Cell c) throws IOException {
        Path file = folder.resolve(c.name().replaceAll("[^a-z0-9]+", "_") + ".sc");
        Files.writeString(file, "image { resolution " + W + " " + H + " " + c.image() + " }\n"
            + "camera { " + c.camera() + " }\ninclude set.sc\n");
        return file;
    }

    private static ImageSettings image(Cell c) {
        ImageSettings image = ImageSettings.SCENE.withThreads(2).withVerbosity(0);
        if (c.bucket() != null) {
            String[] b = c.bucket().split(" ");
            image = image.withBucket(Integer.parseInt(b[0]), b[1]);
        }
        return image;
    }

    private static RenderResult render(Path scene, ImageSettings image, PolicyChoice policy, Path png, Path reference) {
        Outputs outputs = Outputs.NONE.withImage(png);
        if (reference != null) {
            outputs = outputs.withReference(reference);
        }
        List<RenderResult> results = RenderJob.of(scene).withImage(image).withPolicy(policy).withOutputs(outputs)
            .run(NOWHERE, NOWHERE);
        assertEquals(1, results.size());
        return results.get(0);
    }

    private static int[] pixels(Path png) throws IOException {
        BufferedImage image = ImageIO.read(png.toFile());
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("cells")
    @Order(1)
    void lassEqualsSunflowAndItsPatchesEqualFullDepth(Cell c) throws IOException {
        Path scene = scene(c);
        String tag = scene.getFileName().toString().replace(".sc", "");
        ImageSettings image = image(c);
        Path stock = folder.resolve(tag + "-stock.png");
        Path contrast = folder.resolve(tag + "-contrast.png");
        render(scene, image.withSampler("bucket"), new PolicyChoice.Stock(), stock, null);
        render(scene, image, new PolicyChoice.BuiltIn(Policies.CONTRAST), contrast, null);
        int[] stockPixels = pixels(stock);
        assertArrayEquals(stockPixels, pixels(contrast), c + ": the contrast policy against Sunflow's sampler");
        assertTrue(covered(stockPixels) > W * H / 4, c + ": the scene covers the image");

        Path stockFull = folder.resolve(tag + "-stock-full.png");
        Path full = folder.resolve(tag + "-full.png");
        render(scene, image.withSampler("bucket").withAntiAliasing(c.aaMax(), c.aaMax()), new PolicyChoice.Stock(),
            stockFull, null);
        render(scene, image, new PolicyChoice.BuiltIn(Policies.FULL), full, null);
        int[] fullPixels = pixels(full);
        assertArrayEquals(pixels(stockFull), fullPixels, c + ": full depth against Sunflow's aa D D");

        double share = 0.25;
        Path learned = folder.resolve(tag + "-learn.png");
        RenderResult learn = render(scene, image, new PolicyChoice.Learn(null, share, null), learned, full);
        RenderResult.Learning learning = learn.lass().learning();
        assertNotNull(learning.patches(), c + ": --learn traced patches");
        int traced = learning.patches().count();
        List<Patch> patches = LearnPatches.spreadOrder(LearnPatches.choose(grid(c),
            LearnPatches.count(W, H, share)));
        assertTrue(traced >= 2 && traced <= patches.size(), c + ": " + traced + " of " + patches.size() + " patches");
        int[] learnPixels = pixels(learned);
        int checked = 0;
        for (Patch p : patches.subList(0, traced)) {
            var g = p.geometry();
            for (int y = g.y0(); y < g.y0() + g.height(); y++) {
                for (int x = g.x0(); x < g.x0() + g.width(); x++) {
                    int i = x + y * W;
                    assertEquals(fullPixels[i], learnPixels[i], c + ": --learn's patch pixel " + x + "," + y
                        + " against full depth");
                    checked++;
                }
            }
        }
        assertTrue(checked >= 2 * LearnPatches.SIDE * LearnPatches.SIDE, c + ": " + checked + " patch pixels");
        assertTrue(learn.reference().error().psnr() > 30, c + ": --learn's image is near full depth: "
            + learn.reference().error().psnr() + " dB");

        if (c.quality()) {
            RenderResult q = render(scene, image, new PolicyChoice.Learn(null, null, null, 45.0),
                folder.resolve(tag + "-q45.png"), full);
            RenderResult.Quality quality = q.lass().learning().quality();
            assertNotNull(quality, c + ": --quality states its estimate");
            synchronized (QUALITY) {
                QUALITY.add(new QualitySeen(c.name(), q.reference().error().psnr(), quality.lower(), quality.upper()));
            }
        }
    }

    /**
     * The --quality cells' printed 90% intervals against the PSNR measured on the whole image: a
     * calibrated interval holds in 9 of 10 cells on average; with the 11 cells here, fewer than 8
     * holding has a probability of 1.9% for a calibrated interval, so at least 8 must hold; and
     * none may miss by more than 1 dB (the 14 dB of issue 30 is the kind of hole this catches).
     */
    @Test
    @Order(2)
    void qualityIntervalsHoldOftenEnough() {
        assertEquals(cells().filter(Cell::quality).count(), QUALITY.size(),
            "every --quality cell rendered (the matrix runs first)");
        long holds = QUALITY.stream().filter(QualitySeen::holds).count();
        String all = QUALITY.toString();
        assertTrue(holds >= 8, holds + " of " + QUALITY.size() + " intervals hold: " + all);
        for (QualitySeen q : QUALITY) {
            assertTrue(q.outside() <= 1.0, q + " is " + q.outside() + " dB outside its interval");
        }
    }

    /** The grid a cell's image lays out, for its patches. */
    private static SamplerSettings grid(Cell c) {
        Options options = new Options();
        options.addInteger("aa.min", c.aaMin());
        options.addInteger("aa.max", c.aaMax());
        if (c.bucket() != null) {
            options.addInteger("bucket.size", Integer.parseInt(c.bucket().split(" ")[0]));
        }
        String filter = c.image().replaceAll(".*filter (\\S+).*", "$1");
        options.addString("filter", filter);
        return new SamplerSettings(options, W, H);
    }

    private static int covered(int[] pixels) {
        int n = 0;
        for (int p : pixels) {
            n += (p & 0xffffff) != 0 ? 1 : 0;
        }
        return n;
    }
}
