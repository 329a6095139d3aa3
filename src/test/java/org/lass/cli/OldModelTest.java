package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.features.FeatureSet;
import org.lass.model.ModelFile;
import org.lass.model.ModelTarget;

/**
 * A model file written by lass 0.1 before its JSON went through Jackson (made with
 * {@code render scenes/glass.sc -resolution 48 36 -aa 0 2 -filter gaussian -bucket 8 hilbert --learn --save-model}, and its
 * {@code --adaptive} render with that release) still loads, keeps its metadata and renders the
 * same image.
 */
class OldModelTest {
    static final Path MODELS = MainTest.PROJECT.resolve("src/test/resources/models");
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
        CliRun r = MainTest.run("render", LassRenderTest.GLASS, "-resolution", "48", "36", "-aa", "0", "2", "-filter", "gaussian", "-v", "0",
            "--adaptive", MODEL.toString(), "-o", png.toString());
        assertEquals(0, r.code(), r.err());
        assertArrayEquals(LassRenderTest.pixels(IMAGE), LassRenderTest.pixels(png));
    }
}
