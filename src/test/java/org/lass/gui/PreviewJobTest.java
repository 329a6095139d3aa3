package org.lass.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.lass.image.ImageIo;
import org.lass.render.Backend;
import org.lass.render.ImageSettings;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.render.RenderResult;
import org.lass.sampling.Policies;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.testkit.ProjectDir;

/**
 * A preview render is a {@link RenderJob}: the window's render of a job gives the pixels and the
 * typed figures (samples per pixel, rays, policy, cutoff, and for a quality render its target and
 * estimate) that a render of the same job gives, headless. That the preview's and render's flags
 * make that job: {@code cli.MainTest} and {@link PreviewCommandTest}.
 */
class PreviewJobTest {
    static final Path SCENE = ProjectDir.resolve("scenes/gumbo_teapot.sc");
    static final Path MODEL = ProjectDir.resolve("models/gumbo_teapot-j48-t0.1.model");
    static final int W = 160;
    static final int H = 90;

    @TempDir
    Path folder;

    static Stream<Arguments> jobs() {
        return Stream.of(
            Arguments.of(new PolicyChoice.BuiltIn(Policies.CONTRAST)),
            Arguments.of(new PolicyChoice.BuiltIn(Policies.ORACLE)),
            Arguments.of(new PolicyChoice.Learned(MODEL, null, Backend.AUTO)),
            Arguments.of(new PolicyChoice.Learned(MODEL, 0.3, Backend.AUTO)));
    }

    private static RenderJob job(PolicyChoice policy) {
        return RenderJob.of(SCENE).withImage(ImageSettings.SCENE.withResolution(W, H).withAntiAliasing(0, 2)
            .withThreads(2).withVerbosity(0)).withPolicy(policy);
    }

    @ParameterizedTest
    @MethodSource("jobs")
    void aPreviewOfAJobRendersWhatTheJobRenders(PolicyChoice policy) throws Exception {
        RenderJob job = job(policy);
        PreviewRequest request = PreviewRequest.of(job);
        assertEquals(job, request.job(), "the preview renders the job itself");

        JobRun cli = render(job, "cli.png");
        Preview preview = preview(request);
        assertSamePixels(ImageIo.readImage(folder.resolve("cli.png")), preview.model.imageForSaving());
        RenderResult expected = cli.result();
        RenderResult shown = preview.result;
        assertEquals(expected.samples(), shown.samples(), "primary samples and rays");
        assertEquals(expected.lass().policy(), shown.lass().policy());
        assertEquals(expected.lass().model(), shown.lass().model());
        assertEquals(expected.lass().cutoff(), shown.lass().cutoff());
        assertEquals(expected.lass().gridSamplesPerPixel(), shown.lass().gridSamplesPerPixel());
        assertEquals(expected.lass().levels(), shown.lass().levels());
        assertEquals(expected.lass().gridSamplesPerPixel(), preview.model.progress().samplesPerPixel(),
            "the status line's samples per pixel are the result's");
        assertNotNull(preview.renderer.inspectable(preview.model), "a finished lass render can be inspected");
    }

    /** The case: {@code --quality 40} in the preview has {@code render --quality 40}'s bytes and estimate. */
    @Test
    void aQualityRenderInThePreviewIsRenderQuality() throws Exception {
        RenderJob job = job(new PolicyChoice.Stock().withQuality(40.0));
        JobRun cli = render(job, "quality.png");
        PreviewRequest request = PreviewRequest.of(job);
        assertEquals(40.0, request.policy().policy().quality());
        Preview preview = preview(request);
        assertSamePixels(ImageIo.readImage(folder.resolve("quality.png")), preview.model.imageForSaving());
        RenderResult.Quality expected = cli.session().learning().quality();
        RenderResult.Quality shown = preview.result.lass().learning().quality();
        assertNotNull(shown);
        assertEquals(expected, shown, "target, waves, estimate with its interval, met, cheapest");
        assertEquals(cli.result().samples(), preview.result.samples());
        String status = preview.model.statusText();
        assertTrue(status.contains(LearnPreview.quality(shown)), status);
        assertTrue(status.contains(shown.met() ? "), met" : "not met"), status);
        assertTrue(status.contains(String.format(java.util.Locale.ROOT, "(%.2f..%.2f at 90%%)", shown.lower(),
            shown.upper())), status);
    }

    private record Preview(PreviewModel model, PreviewRenderer renderer, RenderResult result) {
    }

    private static Preview preview(PreviewRequest request) throws InterruptedException {
        PreviewModel model = new PreviewModel();
        PreviewRenderer renderer = new PreviewRenderer(model);
        renderer.start(request);
        assertTrue(renderer.awaitIdle(180_000));
        assertEquals(PreviewModel.RenderState.DONE, model.state(), model.statusText());
        RenderResult result = renderer.result(model);
        assertNotNull(result, model.statusText());
        return new Preview(model, renderer, result);
    }

    /** {@code job} rendered as {@code lass render} renders it, writing {@code image}. */
    private JobRun render(RenderJob job, String image) {
        return JobRun.of(job.withOutputs(Jobs.writing(folder.resolve(image))));
    }

    private static void assertSamePixels(BufferedImage expected, BufferedImage shown) {
        assertEquals(W, shown.getWidth());
        assertEquals(H, shown.getHeight());
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                assertEquals(expected.getRGB(x, y), shown.getRGB(x, y), "pixel " + x + "," + y);
            }
        }
    }
}
