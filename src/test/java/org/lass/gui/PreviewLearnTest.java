package org.lass.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.image.ImageIo;
import org.lass.learning.LearnBuckets;
import org.lass.render.RenderResult;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;

/**
 * {@code preview --learn} against {@code render --learn}: the same scene and thread count give
 * the same bytes and the same samples, the window's status follows the phases in order (on this
 * small image the probe finds that learning would not pay, in both), and the inspector replays a
 * bucket with the rule it rendered with.
 */
class PreviewLearnTest {
    private static final int W = 160;
    private static final int H = 96;

    @TempDir
    Path folder;

    @Test
    void theWindowShowsBothPhasesWithRenderLearnsBytes() throws Exception {
        Path scene = GuiTestScenes.spheres(folder, W, H, 0, 2);
        Path cli = folder.resolve("cli.png");
        JobRun run = JobRun.of(RenderJob.of(scene).withImage(Jobs.quiet().withThreads(2))
            .withPolicy(new PolicyChoice.Learn(null, null, null)).withOutputs(Jobs.writing(cli)));
        RenderResult.Session session = run.session();

        PreviewModel model = new PreviewModel();
        List<String> phases = Collections.synchronizedList(new ArrayList<>());
        model.addListener(() -> {
            String phase = model.phase();
            if (phase != null && (phases.isEmpty() || !phases.get(phases.size() - 1).equals(phase))) {
                phases.add(phase);
            }
        });
        PreviewRenderer renderer = new PreviewRenderer(model);
        renderer.start(new PreviewRequest(scene, PreviewChoice.learn(), null, null, 2));
        assertTrue(renderer.awaitIdle(120_000));
        assertEquals(PreviewModel.RenderState.DONE, model.state(), model.statusText());

        BufferedImage expected = ImageIo.readImage(cli);
        BufferedImage shown = model.imageForSaving();
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                assertEquals(expected.getRGB(x, y), shown.getRGB(x, y), "pixel " + x + "," + y);
            }
        }
        assertEquals(String.format(Locale.ROOT, "%.3f", session.gridSamplesPerPixel()),
            String.format(Locale.ROOT, "%.3f", model.progress().samplesPerPixel()), run.out());

        // On an image this small the probe finds that learning would not pay: both fall back to the rule.
        RenderResult.Learning learning = session.learning();
        assertNotNull(learning, run.out());
        assertEquals(8, learning.patches().side(), run.out());
        int probe = learning.patches().count();
        assertTrue(probe == org.lass.learning.LearnBudget.EARLY_PROBE || probe == org.lass.learning.LearnBudget.PROBE,
                run.out());
        assertEquals(RenderResult.Outcome.RULE_BY_PROBE, learning.outcome(), run.out());
        int requested = org.lass.learning.LearnPatches.defaultCount(W, H);
        // Phase 1 counts its patches, then the summary says the rule renders.
        assertEquals("phase 1: full-depth patches 0/" + requested, phases.get(0), phases.toString());
        assertTrue(phases.contains("phase 1: full-depth patches " + probe + "/" + requested), phases.toString());
        assertEquals(-1, indexStarting(phases, "training on "), phases.toString());
        String last = phases.get(phases.size() - 1);
        assertTrue(last.startsWith("full-depth " + probe + " patches"), last);
        assertTrue(last.contains("learning would not pay for itself") && last.contains("buckets "
                + LearnBuckets.bucketsAlong(W, 32) * LearnBuckets.bucketsAlong(H, 32)), last);
        // The samples view has a count for every pixel.
        model.views().show(PreviewViews.ViewKind.SAMPLES);
        for (float v : model.views().values()) {
            assertFalse(Float.isNaN(v));
        }

        // The inspector replays a bucket with the policy it rendered with: the rule's decisions, as many samples.
        PixelInspector.Source source = renderer.inspectable(model);
        assertNotNull(source);
        int inspected = 0;
        for (int bx = 0; bx < LearnBuckets.bucketsAlong(W, 32); bx++) {
            int x = bx * 32 + 17;
            int y = 32 + 20;
            if (inAPatch(x, y)) {
                continue;
            }
            PixelInspector.PixelReport report = PixelInspector.inspect(source, x, y);
            assertEquals(model.progress().samplesAt(x, y), report.replayedSamples(), "pixel " + x + "," + y);
            assertTrue(report.policy().startsWith("Sunflow's contrast rule"), report.policy());
            inspected++;
        }
        assertTrue(inspected > 0);
    }

    /** Whether (x, y) lies in one of the probe's patches (they end at full depth, which a replay does not show). */
    private static boolean inAPatch(int x, int y) {
        org.sunflow.core.Options options = new org.sunflow.core.Options();
        options.addInteger("aa.min", 0);
        options.addInteger("aa.max", 2);
        options.addString("filter", "box");
        org.lass.sampling.SamplerSettings s = new org.lass.sampling.SamplerSettings(options, W, H);
        List<org.lass.sampling.Patch> patches = org.lass.learning.LearnPatches.spreadOrder(
                org.lass.learning.LearnPatches.choose(s, org.lass.learning.LearnPatches.defaultCount(W, H)));
        // (the whole probe: a pixel near a patch the probe may have stopped before is skipped too)
        for (org.lass.sampling.Patch p : patches.subList(0, org.lass.learning.LearnBudget.PROBE)) {
            if (p.distance(x, y) <= 3) {
                return true;
            }
        }
        return false;
    }

    private static int indexStarting(List<String> list, String prefix) {
        for (int i = 0; i < list.size(); i++) {
            if (list.get(i).startsWith(prefix)) {
                return i;
            }
        }
        return -1;
    }
}
