package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.features.FeatureSet;
import org.lass.model.ModelFile;
import org.lass.model.ModelTarget;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.testkit.ProjectDir;

/**
 * A model file written by lass 0.1 before its JSON went through Jackson (made with
 * {@code render scenes/glass.sc -resolution 48 36 -aa 0 2 -filter gaussian -bucket 8 hilbert --learn --save-model}, and its
 * {@code --adaptive} render with that release) still loads, keeps its metadata and renders the
 * same image.
 */
class OldModelTest {
    static final Path MODELS = ProjectDir.resolve("src/test/resources/models");
    static final Path MODEL = MODELS.resolve("glass-learned-0.1.lassmodel");
    static final Path IMAGE = MODELS.resolve("glass-learned-0.1.png");

    @TempDir
    Path folder;

    @Test
    void loadsAndRendersTheSameImage() throws IOException {
        ModelFile model = ModelFile.load(MODEL);
        assertEquals(FeatureSet.CONTEXT, model.labels().featureSet());
        assertEquals(ModelTarget.CLASS, model.target());
        assertEquals(0.4, model.labels().cutoff());
        assertEquals(2.0, model.labels().levelScale());
        assertEquals(Integer.valueOf(2), model.labels().aaMaxDepth());
        Path png = folder.resolve("now.png");
        JobRun.of(Jobs.of("glass.sc").withImage(Jobs.image(48, 36, 0, 2).withFilter("gaussian"))
            .withPolicy(new PolicyChoice.Learned(MODEL, null, null)).withOutputs(Jobs.writing(png))).result();
        assertArrayEquals(pixels(IMAGE), pixels(png));
    }

    private static int[] pixels(Path png) throws IOException {
        java.awt.image.BufferedImage image = javax.imageio.ImageIO.read(png.toFile());
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }
}
