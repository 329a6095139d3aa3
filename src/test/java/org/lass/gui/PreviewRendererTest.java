package org.lass.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicBoolean;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.render.ImageSettings;
import org.lass.render.LabelSettings;
import org.lass.render.RenderJob;
import org.lass.render.TrainingSettings;
import org.lass.render.UsageException;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;

/** Real renders of a small scene into the preview model, headless: progress, views, cancel, restart. */
class PreviewRendererTest {
    @TempDir
    Path folder;

    private static PreviewRequest request(Path scene, String policy, int w, int h, int aaMin, int aaMax, int threads) {
        return new PreviewRequest(scene, PreviewChoice.named(policy), new int[] {w, h}, new int[] {aaMin, aaMax},
                threads);
    }

    private static boolean renderThreadsAlive() {
        return Thread.getAllStackTraces().keySet().stream()
                .anyMatch(t -> t.isAlive() && (t.getName().startsWith("lass-preview-render")
                        || t.getName().startsWith("lass-bucket")));
    }

    @Test
    void fullPolicyFillsEveryBucketAndEveryPixelReachesTheMaxDepth() throws Exception {
        Path scene = GuiTestScenes.spheres(folder, 40, 24, 0, 0);
        PreviewModel model = new PreviewModel();
        PreviewRenderer renderer = new PreviewRenderer(model);
        renderer.start(request(scene, "full", 40, 24, 0, 1, 2));
        assertTrue(renderer.awaitIdle(60_000));
        assertEquals(PreviewModel.RenderState.DONE, model.state(), model.statusText());
        assertEquals(40, model.width());
        assertEquals(24, model.height());
        assertEquals(model.progress().totalBuckets(), model.progress().bucketsDone());
        assertEquals(2, model.progress().totalBuckets(), "40x24 in Sunflow's default 32-pixel buckets");
        model.views().show(PreviewViews.ViewKind.SAMPLES);
        for (float v : model.views().values()) {
            assertEquals(4f, v, "full refinement at depth 1 puts 4 grid samples in every pixel");
        }
        model.views().show(PreviewViews.ViewKind.LEVELS);
        for (float v : model.views().values()) {
            assertEquals(1f, v);
        }
        assertTrue(model.progress().samplesPerPixel() >= 4, "the sampler's figure counts the filter border too");
        assertTrue(model.statusText().contains("rays"), model.statusText());
        assertTrue(model.views().legendText().contains("L0 "), model.views().legendText());
    }

    @Test
    void contrastPolicyRefinesOnlySomePixels() throws Exception {
        Path scene = GuiTestScenes.spheres(folder, 48, 32, 0, 0);
        PreviewModel model = new PreviewModel();
        PreviewRenderer renderer = new PreviewRenderer(model);
        renderer.start(request(scene, "contrast", 48, 32, 0, 2, 1));
        assertTrue(renderer.awaitIdle(60_000));
        assertEquals(PreviewModel.RenderState.DONE, model.state(), model.statusText());
        model.views().show(PreviewViews.ViewKind.LEVELS);
        float[] levels = model.views().values();
        int[] perLevel = new int[3];
        for (float v : levels) {
            perLevel[(int) v]++;
        }
        assertTrue(perLevel[0] > 0, "flat areas stay at level 0");
        assertTrue(perLevel[2] > 0, "edges reach the max depth");
        assertEquals(0, model.views().legendMin());
        assertEquals(2, model.views().legendMax());
    }

    @Test
    void cancelStopsAfterTheCurrentBuckets() throws Exception {
        Path scene = GuiTestScenes.spheres(folder, 256, 192, 0, 0);
        PreviewModel model = new PreviewModel();
        PreviewRenderer renderer = new PreviewRenderer(model);
        AtomicBoolean asked = new AtomicBoolean();
        model.addListener(() -> {
            if (model.progress().bucketsDone() >= 1 && asked.compareAndSet(false, true)) {
                new Thread(model::requestCancel).start();
            }
        });
        renderer.start(request(scene, "full", 256, 192, 0, 2, 1));
        assertTrue(renderer.awaitIdle(60_000));
        assertEquals(PreviewModel.RenderState.CANCELLED, model.state(), model.statusText());
        assertTrue(model.progress().bucketsDone() < model.progress().totalBuckets(),
                model.progress().bucketsDone() + " of " + model.progress().totalBuckets() + " buckets");
        assertFalse(renderThreadsAlive());
    }

    @Test
    void aSecondRenderCancelsTheFirstAndWaitsForIt() throws Exception {
        Path big = GuiTestScenes.spheres(folder, 256, 192, 0, 0);
        PreviewModel model = new PreviewModel();
        PreviewRenderer renderer = new PreviewRenderer(model);
        renderer.start(request(big, "full", 256, 192, 0, 2, 1));
        while (model.progress().bucketsDone() == 0 && renderer.busy()) {
            Thread.sleep(5);
        }
        renderer.start(request(big, "contrast", 32, 24, 0, 1, 1));
        assertTrue(renderer.awaitIdle(60_000));
        assertEquals(PreviewModel.RenderState.DONE, model.state(), model.statusText());
        assertEquals(32, model.width(), "the model shows the second render");
        assertEquals(model.progress().totalBuckets(), model.progress().bucketsDone());
        renderer.shutdown();
        assertFalse(renderThreadsAlive());
    }

    @Test
    void problemsBecomeAFailedStateWithAOneLineMessage() throws Exception {
        PreviewModel model = new PreviewModel();
        PreviewRenderer renderer = new PreviewRenderer(model);
        renderer.start(request(folder.resolve("missing.sc"), "contrast", 32, 24, 0, 1, 1));
        assertTrue(renderer.awaitIdle(60_000));
        assertEquals(PreviewModel.RenderState.FAILED, model.state());
        assertTrue(model.message().contains("missing.sc"), model.message());
        assertFalse(model.message().contains("\n"));

        Path scene = GuiTestScenes.spheres(folder, 32, 24, 0, 0);
        renderer.start(new PreviewRequest(scene, PreviewChoice.named("full"), new int[] {0, 24}, null, 1));
        assertTrue(renderer.awaitIdle(60_000));
        assertEquals(PreviewModel.RenderState.FAILED, model.state());
        assertTrue(model.message().contains("width"), model.message());
    }

    @Test
    void badPolicyChoicesGetRendersMessages() throws Exception {
        UsageException unknown = assertThrows(UsageException.class, () -> PreviewChoice.named("sharpest"));
        assertTrue(unknown.getMessage().contains("unknown policy"), unknown.getMessage());
        Path scene = GuiTestScenes.spheres(folder, 32, 24, 0, 1);
        PreviewRequest negative = new PreviewRequest(scene, PreviewChoice.named("oracle"), ImageSettings.SCENE,
                new LabelSettings(null, -1.0, null), TrainingSettings.DEFAULT, null);
        UsageException threshold = assertThrows(UsageException.class, () -> negative.job().checked());
        assertTrue(threshold.getMessage().startsWith("--threshold must be a finite number >= 0"), threshold.getMessage());
        PreviewModel model = new PreviewModel();
        PreviewRenderer renderer = new PreviewRenderer(model);
        renderer.start(negative);
        assertTrue(renderer.awaitIdle(60_000));
        assertEquals(PreviewModel.RenderState.FAILED, model.state());
        assertTrue(model.message().endsWith(threshold.getMessage()), "a render of the job fails as render does: "
                + model.message());
        assertThrows(UsageException.class, () -> PreviewChoice.named("contrast").withQuality(40.0),
                "a built-in policy takes no quality target");
        assertThrows(IllegalArgumentException.class,
                () -> renderer.start(new PreviewRequest(null, PreviewChoice.defaults(), (int[]) null, null, null)));
    }

    @Test
    void trainingChoiceRendersFullAndSaysHowToTrain() throws Exception {
        Path scene = GuiTestScenes.spheres(folder, 32, 24, 0, 0);
        PreviewModel model = new PreviewModel();
        PreviewRenderer renderer = new PreviewRenderer(model);
        PreviewChoice training = PreviewChoice.training(Path.of("models/spheres.model"));
        assertEquals(new org.lass.render.PolicyChoice.BuiltIn(org.lass.sampling.Policies.FULL), training.policy(),
                "the preview shows the pass with the full policy and trains nothing");
        renderer.start(new PreviewRequest(scene, training, null, new int[] {0, 1}, 1));
        assertTrue(renderer.awaitIdle(60_000));
        assertEquals(PreviewModel.RenderState.DONE, model.state(), model.statusText());
        assertTrue(model.statusText().contains("./lass render SCENE --train models/spheres.model"), model.statusText());
        model.views().show(PreviewViews.ViewKind.SAMPLES);
        for (float v : model.views().values()) {
            assertEquals(4f, v);
        }
    }

    @Test
    void iprRendersWithSunflowsProgressiveSamplerAsTheCommandLineDoes() throws Exception {
        Path scene = GuiTestScenes.spheres(folder, 40, 30, 0, 1);
        PreviewModel model = new PreviewModel();
        PreviewRenderer renderer = new PreviewRenderer(model);
        renderer.start(new PreviewRequest(scene, PreviewChoice.ipr(), null, null, 1));
        assertTrue(renderer.awaitIdle(60_000));
        assertEquals(PreviewModel.RenderState.DONE, model.state(), model.statusText());
        assertEquals(40 * 30, model.progress().renderedPixels());
        assertFalse(model.statusText().contains("buckets"), "a progressive render has no buckets: " + model.statusText());
        assertTrue(renderer.inspectable(model) == null, "Sunflow's sampler leaves no nodes to inspect");
        Path cli = folder.resolve("ipr.png");
        JobRun.of(RenderJob.of(scene).withImage(Jobs.quiet().withSampler("ipr").withThreads(1))
            .withOutputs(Jobs.writing(cli))).result();
        java.awt.image.BufferedImage expected = org.lass.image.ImageIo.readImage(cli);
        java.awt.image.BufferedImage shown = model.imageForSaving();
        for (int y = 0; y < 30; y++) {
            for (int x = 0; x < 40; x++) {
                assertEquals(expected.getRGB(x, y), shown.getRGB(x, y), "pixel " + x + "," + y);
            }
        }
    }
}
