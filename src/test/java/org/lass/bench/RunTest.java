package org.lass.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintStream;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.lass.image.ImageBuffer;
import org.lass.metrics.ErrorMetrics;
import org.lass.render.ImageSettings;
import org.lass.render.Outputs;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.render.Rendered;
import org.lass.render.UsageException;
import org.lass.sampling.FullDepthStore;
import org.lass.sampling.FullPolicy;
import org.lass.sampling.Policies;
import org.lass.sampling.RenderSession;
import org.lass.testkit.ProjectDir;

/**
 * The bench's renders are typed jobs (issue 33): a prepared session's render and replay, Sunflow's
 * stock render, and the colours measured as written (divided by coverage) on a scene against the void.
 */
class RunTest {
    private static final Path SCENE = ProjectDir.path().resolve("scenes/field/void_silhouettes.sc");
    private static final ImageSettings IMAGE = ImageSettings.SCENE.withResolution(32, 18).withAntiAliasing(0, 2)
        .withFilter("gaussian").withThreads(2);
    private static final PrintStream LOG = new PrintStream(PrintStream.nullOutputStream());

    @Test
    void replayedContrastPolicyIsSunflowsRenderAsWritten() {
        FullDepthStore store = new FullDepthStore();
        Run full = Run.lass(SCENE, IMAGE, new RenderSession("full", s -> new FullPolicy()).addObserver(store), LOG);
        Run stock = Run.stock(SCENE, IMAGE, 0, 2, Run.CONTRAST, LOG);
        Run traced = Run.lass(SCENE, IMAGE, RenderSession.builtIn(Policies.CONTRAST, null), LOG);
        Run replayed = Run.lass(SCENE, IMAGE, RenderSession.builtIn(Policies.CONTRAST, null).replayFrom(store), LOG);

        assertTrue(Double.isInfinite(ErrorMetrics.compare(replayed.image(), stock.image()).psnr()));
        assertTrue(Double.isInfinite(ErrorMetrics.compare(traced.image(), stock.image()).psnr()));
        // A replay traces no eye ray; its samples are the grid's, the traced render's.
        assertEquals(traced.primarySamplesPerPixel(), replayed.primarySamplesPerPixel(), 1e-12);
        assertTrue(replayed.primarySamplesPerPixel() < full.primarySamplesPerPixel());
        assertEquals("contrast", replayed.result().lass().policy());
        assertNotNull(replayed.samplesPerPixel());
        assertNull(stock.samplesPerPixel());
        assertNull(stock.result().lass());
        assertTrue(Double.isNaN(stock.policyShare()));
        assertEquals("bucket", stock.result().sampler());
    }

    @Test
    void imageIsColourOverCoverage() {
        Rendered frame = Run.rendered(RenderJob.of(SCENE).withImage(IMAGE)
            .withPolicy(new PolicyChoice.Prepared(new RenderSession("full", s -> new FullPolicy()))), LOG);
        ImageBuffer premultiplied = frame.image().toLinearImage();
        ImageBuffer written = Run.of(frame).image();
        int partial = 0;
        for (int y = 0; y < written.height(); y++) {
            for (int x = 0; x < written.width(); x++) {
                float a = premultiplied.alpha(x, y);
                if (a > 0 && a < 1) {
                    partial++;
                    for (int c = 0; c < 3; c++) {
                        assertEquals(premultiplied.rgb(x, y, c) / a, written.rgb(x, y, c), 1e-6f);
                    }
                }
            }
        }
        assertTrue(partial > 0, "the silhouettes leave pixels partly against the void");
    }

    @Test
    void preparedSessionRendersOneFrameAndWritesNothing() {
        RenderJob job = RenderJob.of(SCENE).withImage(IMAGE)
            .withPolicy(new PolicyChoice.Prepared(new RenderSession("full", s -> new FullPolicy())));
        assertThrows(UsageException.class, () -> Run.rendered(job.withOutputs(Outputs.NONE.withImage(
            Path.of("never.png"))), LOG));
        assertThrows(UsageException.class, () -> Run.rendered(job.withFrames(new RenderJob.Frames(1, 2)), LOG));
        assertThrows(UsageException.class, () -> Run.rendered(job.withImage(IMAGE.withSampler("bucket")), LOG));
    }
}
