package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.lass.sampling.Policies;
import org.lass.testkit.ProjectDir;

/**
 * A scene whose error sits in few pixels: glossy Ward and phong shaders (exponents up to 400) lit
 * only by two small mesh lights, so the error a coarse setting leaves is in the small sharp
 * highlights. {@code --quality}'s printed 90% interval must hold the PSNR the image measures
 * against full depth, within 0.5 dB (a uniform draw of the pixels missed the highlights here and
 * stated intervals 1.9 to 2.1 dB above the measured PSNR at both targets).
 */
class QualityHighlightsTest {
    private static final PrintStream NOWHERE = new PrintStream(PrintStream.nullOutputStream());
    private static final Path SCENE = ProjectDir.resolve("scenes/field/glossy_small_lights.sc");
    private static final ImageSettings IMAGE = ImageSettings.SCENE.withResolution(320, 180).withThreads(2)
        .withVerbosity(0);

    @TempDir
    static Path folder;
    static Path full;

    @BeforeAll
    static void renderFullDepth() {
        full = folder.resolve("full.png");
        RenderJob.of(SCENE).withImage(IMAGE).withPolicy(new PolicyChoice.BuiltIn(Policies.FULL))
            .withOutputs(Outputs.NONE.withImage(full)).run(NOWHERE, NOWHERE);
    }

    @ParameterizedTest(name = "--quality {0}")
    @ValueSource(doubles = {40, 45})
    void theIntervalHoldsTheMeasuredPsnr(double target) {
        List<RenderResult> results = RenderJob.of(SCENE).withImage(IMAGE)
            .withPolicy(new PolicyChoice.Learn(null, null, null, target))
            .withOutputs(Outputs.NONE.withImage(folder.resolve("q.png")).withReference(full)).run(NOWHERE, NOWHERE);
        assertEquals(1, results.size());
        RenderResult r = results.get(0);
        RenderResult.Quality q = r.lass().learning().quality();
        assertNotNull(q, "--quality states its estimate");
        double measured = r.reference().error().psnr();
        String seen = String.format("measured %.2f dB, estimate %.2f (%.2f to %.2f)", measured, q.estimate(), q.lower(),
            q.upper());
        assertTrue(measured >= q.lower() - 0.5 && measured <= q.upper() + 0.5, seen);
    }
}
