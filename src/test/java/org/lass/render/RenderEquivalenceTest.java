package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Path;

import javax.imageio.ImageIO;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.io.TempDir;
import org.lass.scene.SunflowLog;
import org.sunflow.SunflowAPI;
import org.sunflow.core.Display;
import org.sunflow.core.display.FileDisplay;
import org.sunflow.core.parser.SCParser;
import org.sunflow.image.Color;

import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.testkit.ProjectDir;

/** A render of a typed job gives exactly what Sunflow's own API gives with its bucket sampler. */
class RenderEquivalenceTest {
    static final Path SCENES = ProjectDir.path().resolve("scenes");

    @TempDir
    Path folder;

    @ParameterizedTest
    @ValueSource(strings = {"edges.sc", "textured_plane.sc", "interior.sc"})
    void lassRenderEqualsSunflowsBucketSampler(String sceneName) throws Exception {
        Path scene = SCENES.resolve(sceneName);
        Path lassPng = folder.resolve("lass.png");
        Rendered lass = JobRun.of(RenderJob.of(scene).withImage(Jobs.image(32, 24, 0, 2).withSampler("bucket")
            .withThreads(2)).withOutputs(Jobs.writing(lassPng))).frame();

        // The same scene straight through Sunflow: its own parser, options and bucket sampler.
        Path directPng = folder.resolve("direct.png");
        SunflowLog.install().verbosity(0);
        SunflowAPI api = new SunflowAPI();
        api.searchpath("texture", scene.getParent().toString());
        new SCParser().parse(scene.toString(), api);
        api.parameter("resolutionX", 32);
        api.parameter("resolutionY", 24);
        api.parameter("aa.min", 0);
        api.parameter("aa.max", 2);
        api.parameter("sampler", "bucket");
        api.parameter("threads", 2);
        api.options(SunflowAPI.DEFAULT_OPTIONS);
        PixelKeeper direct = new PixelKeeper(new FileDisplay(directPng.toString()));
        api.render(SunflowAPI.DEFAULT_OPTIONS, direct);

        assertEquals(32, lass.image().width());
        assertArrayEquals(direct.rgb, lass.image().rgbPixels(), "float RGB, pixel for pixel");
        assertArrayEquals(direct.alpha, lass.image().alphaPixels(), "alpha, pixel for pixel");
        assertArrayEquals(decode(directPng), decode(lassPng), "8-bit PNG values");
        assertEquals(direct.rgb.length / 3, lass.stats().pixels());
    }

    private static int[] decode(Path png) throws Exception {
        BufferedImage image = ImageIO.read(new File(png.toString()));
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    /** A minimal display of the test's own, so lass's CapturingDisplay is not checked against itself. */
    private static final class PixelKeeper implements Display {
        private final Display next;
        private int width;
        float[] rgb;
        float[] alpha;

        PixelKeeper(Display next) {
            this.next = next;
        }

        @Override
        public synchronized void imageBegin(int w, int h, int bucketSize) {
            width = w;
            rgb = new float[w * h * 3];
            alpha = new float[w * h];
            next.imageBegin(w, h, bucketSize);
        }

        @Override
        public void imagePrepare(int x, int y, int w, int h, int id) {
            next.imagePrepare(x, y, w, h, id);
        }

        @Override
        public synchronized void imageUpdate(int x, int y, int w, int h, Color[] data, float[] alphas) {
            for (int j = 0; j < h; j++) {
                for (int i = 0; i < w; i++) {
                    int p = (x + i) + (y + j) * width;
                    float[] c = data[i + j * w].getRGB();
                    System.arraycopy(c, 0, rgb, 3 * p, 3);
                    alpha[p] = alphas[i + j * w];
                }
            }
            next.imageUpdate(x, y, w, h, data, alphas);
        }

        @Override
        public synchronized void imageFill(int x, int y, int w, int h, Color c, float a) {
            for (int j = 0; j < h; j++) {
                for (int i = 0; i < w; i++) {
                    int p = (x + i) + (y + j) * width;
                    System.arraycopy(c.getRGB(), 0, rgb, 3 * p, 3);
                    alpha[p] = a;
                }
            }
            next.imageFill(x, y, w, h, c, a);
        }

        @Override
        public void imageEnd() {
            next.imageEnd();
        }
    }
}
