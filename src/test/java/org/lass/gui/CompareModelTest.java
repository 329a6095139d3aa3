package org.lass.gui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.metrics.ErrorMetrics;
import org.lass.image.ImageBuffer;

/**
 * The compare state without a window, on two real renders of one scene (contrast and full, one
 * after the other in one renderer job): the side-by-side, wipe and difference pictures are
 * built from the two renders' own images pixel for pixel, views follow on both sides, and the
 * status line carries each side's figures and PSNR against a reference.
 */
class CompareModelTest {
    private static final int W = 48;
    private static final int H = 32;

    @TempDir
    static Path folder;
    static CompareModel compare;

    @BeforeAll
    static void renderBoth() throws Exception {
        Path scene = GuiTestScenes.spheres(folder, W, H, 0, 2);
        PreviewModel a = new PreviewModel();
        PreviewModel b = new PreviewModel();
        PreviewRenderer renderer = new PreviewRenderer(a);
        PreviewRequest contrast = new PreviewRequest(scene, PreviewChoice.named("contrast"), null, null, 2);
        renderer.startAll(List.of(new PreviewRenderer.Step(contrast, a),
                new PreviewRenderer.Step(contrast.withPolicy(PreviewChoice.named("full")), b)));
        assertTrue(renderer.awaitIdle(60_000));
        assertEquals(PreviewModel.RenderState.DONE, a.state(), a.statusText());
        assertEquals(PreviewModel.RenderState.DONE, b.state(), b.statusText());
        compare = new CompareModel(a, b);
    }

    private static void assertRegion(BufferedImage expected, BufferedImage actual, int x0, int y0, int columns) {
        for (int y = 0; y < expected.getHeight(); y++) {
            for (int x = 0; x < columns; x++) {
                assertEquals(expected.getRGB(x, y) & 0xffffff, actual.getRGB(x0 + x, y0 + y) & 0xffffff,
                        "pixel " + x + "," + y);
            }
        }
    }

    @Test
    void sideBySidePutsAThenBWithAGap() {
        compare.setMode(CompareModel.Mode.SIDE_BY_SIDE);
        compare.setView(PreviewViews.ViewKind.IMAGE);
        BufferedImage picture = compare.image();
        assertEquals(2 * W + CompareModel.GAP, picture.getWidth());
        assertEquals(H, picture.getHeight());
        BufferedImage a = compare.a().displayImage();
        BufferedImage b = compare.b().displayImage();
        assertRegion(a, picture, 0, 0, W);
        assertRegion(b, picture, W + CompareModel.GAP, 0, W);
        assertEquals(ImagePanel.BACKGROUND, picture.getRGB(W, 0) & 0xffffff);
        // (On this small diffuse scene contrast and full give the same bytes; their samples differ.)
        assertNotEquals(compare.a().progress().samplesPerPixel(), compare.b().progress().samplesPerPixel());
    }

    @Test
    void wipeShowsALeftOfTheDividerAndBRightOfItInEveryView() {
        compare.setMode(CompareModel.Mode.WIPE);
        for (PreviewViews.ViewKind view : List.of(PreviewViews.ViewKind.IMAGE, PreviewViews.ViewKind.SAMPLES)) {
            compare.setView(view);
            compare.setWipe(0.25);
            BufferedImage picture = compare.image();
            BufferedImage a = compare.a().views().image();
            BufferedImage b = compare.b().views().image();
            assertEquals(a.getWidth(), picture.getWidth());
            int divider = CompareModel.wipeColumn(0.25, W);
            assertEquals(W / 4, divider, "a share of the render's width, whatever the legend's");
            for (int y = 0; y < a.getHeight(); y++) {
                for (int x = 0; x < a.getWidth(); x++) {
                    int expected = x < divider ? a.getRGB(x, y) : x == divider ? CompareModel.DIVIDER : b.getRGB(x, y);
                    assertEquals(expected & 0xffffff, picture.getRGB(x, y) & 0xffffff, view + " pixel " + x + "," + y);
                }
            }
        }
        // In the samples view the full side holds 16 samples in every pixel, the contrast side fewer somewhere.
        float[] full = compare.b().views().valuesOf(PreviewViews.ViewKind.SAMPLES);
        float[] contrast = compare.a().views().valuesOf(PreviewViews.ViewKind.SAMPLES);
        for (float v : full) {
            assertEquals(16f, v);
        }
        float least = Float.MAX_VALUE;
        for (float v : contrast) {
            least = Math.min(least, v);
        }
        assertEquals(1f, least);
        // Both sides' legends span the union of their data, so a colour means one count on both.
        compare.setView(PreviewViews.ViewKind.SAMPLES);
        compare.image();
        assertEquals(1.0, compare.a().views().legendMin());
        assertEquals(1.0, compare.b().views().legendMin());
        assertEquals(16.0, compare.a().views().legendMax());
        assertEquals(16.0, compare.b().views().legendMax());
        assertThrows(IllegalArgumentException.class, () -> compare.setWipe(1.5));
        compare.setView(PreviewViews.ViewKind.IMAGE);
    }

    @Test
    void differenceIsThePerPixelErrorBetweenTheTwo() {
        float[] expected = ErrorMetrics.perPixelError(compare.a().linearImage(), compare.b().linearImage());
        assertArrayEquals(expected, compare.differenceValues());
        compare.setMode(CompareModel.Mode.DIFFERENCE);
        BufferedImage picture = compare.image();
        assertTrue(picture.getWidth() >= W && picture.getHeight() > H, "a heatmap with its legend");
    }

    @Test
    void statusGivesBothSidesAndPsnrAgainstTheReference() {
        ImageBuffer reference = compare.b().linearImage();
        compare.setReference(reference, "full render");
        String text = compare.statusText();
        assertTrue(text.contains(String.format(java.util.Locale.ROOT, "%.3f spp", compare.a().progress().samplesPerPixel())), text);
        assertTrue(text.contains(String.format(java.util.Locale.ROOT, "%.3f spp", compare.b().progress().samplesPerPixel())), text);
        assertTrue(text.contains("A contrast"), text);
        assertTrue(text.contains("B full"), text);
        double psnr = ErrorMetrics.compare(compare.a().linearImage(), reference).psnr();
        assertEquals(psnr, compare.a().progress().errorReport().psnr(), 1e-9);
        assertTrue(text.contains("PSNR " + compare.a().progress().errorReport().psnrText()), text);
        assertTrue(Double.isInfinite(compare.b().progress().errorReport().psnr()), "the reference itself");
        double ratio = compare.b().progress().samplesPerPixel() / compare.a().progress().samplesPerPixel();
        assertTrue(text.contains(String.format(java.util.Locale.ROOT, "B/A samples %.3fx", ratio)), text);
        assertTrue(ratio > 1, "full takes more samples than contrast: " + ratio);
        // The error view is now available on both sides.
        compare.setView(PreviewViews.ViewKind.ERROR);
        compare.setView(PreviewViews.ViewKind.IMAGE);
    }
}
