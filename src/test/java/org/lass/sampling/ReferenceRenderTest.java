package org.lass.sampling;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.ImageFile;
import org.lass.scene.LoadedScene;
import org.lass.scene.Renderer;
import org.lass.scene.SceneLoader;

/**
 * lass's full and contrast policies reproduce the stock-Sunflow reference renders kept in the
 * test resources, byte for byte on the decoded 8-bit image, and a fresh stock render still
 * matches its reference (so a changed Sunflow build is caught, not mistaken for a lass bug).
 */
class ReferenceRenderTest {
    @TempDir
    Path folder;

    static Stream<ReferenceRenders.Case> cases() {
        return ReferenceRenders.CASES.stream();
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("cases")
    void lassEqualsTheStockReference(ReferenceRenders.Case c) throws IOException {
        LassSampler.register();
        Path reference = ReferenceRenders.folder().resolve(c.fileName());
        assertTrue(Files.isRegularFile(reference), "missing reference " + reference
            + " (regenerate with ReferenceRenders.main)");
        LoadedScene scene = SceneLoader.load(ReferenceRenders.scenes().resolve(c.scene()));
        Path lass = folder.resolve("lass.png");
        scene.apply(c.lassOptions());
        try (ImageFile file = ImageFile.create(lass)) {
            Renderer.render(scene, new CapturingDisplay(file.display()));
            file.commit();
        }
        assertArrayEquals(pixels(reference), pixels(lass), "lass " + c.policy() + " differs from " + reference);

        Path stock = folder.resolve("stock.png");
        scene.apply(c.stockOptions());
        try (ImageFile file = ImageFile.create(stock)) {
            Renderer.render(scene, new CapturingDisplay(file.display()));
            file.commit();
        }
        assertArrayEquals(pixels(reference), pixels(stock), "stock Sunflow no longer gives its reference render");
    }

    static int[] pixels(Path png) throws IOException {
        BufferedImage image = ImageIO.read(png.toFile());
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }
}
