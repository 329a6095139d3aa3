package org.lass.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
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
import org.lass.cli.CliRun;
import org.lass.testkit.ProjectDir;

/**
 * A preview render is a {@link RenderJob}: the window's render of a job gives the pixels and the
 * typed figures (samples per pixel, rays, policy, cutoff, and for a quality render its target and
 * estimate) that {@code lass render} gives for the same job on the command line, headless.
 */
class PreviewJobTest {
    static final Path SCENE = ProjectDir.resolve("scenes/gumbo_teapot.sc");
    static final Path MODEL = ProjectDir.resolve("models/gumbo_teapot-j48-t0.1.model");
    static final int W = 160;
    static final int H = 90;
    static final String[] SIZE = {"-resolution", "" + W, "" + H, "-aa", "0", "2", "-threads", "2", "-v", "0"};

    @TempDir
    Path folder;

    static Stream<Arguments> jobs() {
        return Stream.of(
            Arguments.of(new PolicyChoice.BuiltIn(Policies.CONTRAST), new String[] {"--policy", "contrast"}),
            Arguments.of(new PolicyChoice.BuiltIn(Policies.ORACLE), new String[] {"--policy", "oracle"}),
            Arguments.of(new PolicyChoice.Learned(MODEL, null, Backend.AUTO), new String[] {"--adaptive", MODEL.toString()}),
            Arguments.of(new PolicyChoice.Learned(MODEL, 0.3, Backend.AUTO), new String[] {"--adaptive", MODEL.toString(),
                "--cutoff", "0.3"}));
    }

    private static RenderJob job(PolicyChoice policy) {
        return RenderJob.of(SCENE).withImage(ImageSettings.SCENE.withResolution(W, H).withAntiAliasing(0, 2)
            .withThreads(2).withVerbosity(0)).withPolicy(policy);
    }

    @ParameterizedTest
    @MethodSource("jobs")
    void aPreviewOfAJobRendersWhatLassRenderRenders(PolicyChoice policy, String[] flags) throws Exception {
        RenderJob job = job(policy);
        PreviewRequest request = PreviewRequest.of(job);
        assertEquals(job, request.job(), "the preview renders the job itself");
        assertEquals(job, org.lass.cli.RenderCommand.sparkJob(args(flags)).withImage(job.image()),
            "and it is the job of render's flags");

        CliRun cli = render(flags, "cli.png");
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
        CliRun cli = render(new String[] {"--quality", "40"}, "quality.png");
        PreviewCommand command = new PreviewCommand();
        new picocli.CommandLine(command).parseArgs(args(new String[] {"--quality", "40"}).toArray(String[]::new));
        PreviewRequest request = command.prepare().request();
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

    private CliRun render(String[] flags, String image) {
        List<String> args = new ArrayList<>(List.of("render"));
        args.addAll(args(flags));
        args.addAll(List.of("-o", folder.resolve(image).toString()));
        return CliRun.of(args.toArray(String[]::new)).ok();
    }

    private static List<String> args(String[] flags) {
        List<String> args = new ArrayList<>(List.of(SCENE.toString()));
        args.addAll(List.of(SIZE));
        args.addAll(List.of(flags));
        return args;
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
