package org.lass.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.cli.Main;
import org.lass.metrics.ImageIo;
import org.lass.sampling.LearnBuckets;

/**
 * {@code preview --learn} against {@code render --learn}: the same scene and thread count give
 * the same bytes and the same samples, the window's status follows the two phases in order, and
 * the inspector shows the learned model's output with the decision it implies on an adaptive
 * bucket and the full policy on a training bucket.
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
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int code = Main.run(new String[] {"render", scene.toString(), "--learn", "-threads", "2", "-v", "0", "-o",
            cli.toString()}, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
        String summary = out.toString(StandardCharsets.UTF_8);
        assertEquals(0, code, err.toString(StandardCharsets.UTF_8));

        PreviewModel model = new PreviewModel();
        List<String> phases = Collections.synchronizedList(new ArrayList<>());
        model.addListener(() -> {
            String phase = model.phase();
            if (phase != null && (phases.isEmpty() || !phases.get(phases.size() - 1).equals(phase))) {
                phases.add(phase);
            }
        });
        PreviewRenderer renderer = new PreviewRenderer(model);
        renderer.start(new PreviewRequest(scene, PolicyChoice.learn(), null, null, 2));
        assertTrue(renderer.awaitIdle(120_000));
        assertEquals(PreviewModel.RenderState.DONE, model.state(), model.statusText());

        BufferedImage expected = ImageIo.readImage(cli);
        BufferedImage shown = model.imageForSaving();
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                assertEquals(expected.getRGB(x, y), shown.getRGB(x, y), "pixel " + x + "," + y);
            }
        }
        Matcher spp = Pattern.compile("grid samples/pixel:\\s+([0-9.]+)").matcher(summary);
        assertTrue(spp.find(), summary);
        assertEquals(spp.group(1), String.format(Locale.ROOT, "%.3f", model.samplesPerPixel()));

        int bucketsX = LearnBuckets.bucketsAlong(W, 32);
        int bucketsY = LearnBuckets.bucketsAlong(H, 32);
        int training = LearnBuckets.count(bucketsX, bucketsY, LearnBuckets.defaultShare(bucketsX, bucketsY));
        assertTrue(summary.contains("full-depth buckets  " + training + " of " + bucketsX * bucketsY)
                || summary.matches("(?s).*full-depth buckets:?\\s+" + training + " of .*"), summary);
        // Phase 1 counts its buckets, then training, then phase 2, then the summary.
        assertEquals("phase 1: full-depth buckets 0/" + training, phases.get(0), phases.toString());
        int trainingAt = indexStarting(phases, "training on ");
        int adaptiveAt = indexStarting(phases, "phase 2: adaptive");
        assertTrue(phases.indexOf("phase 1: full-depth buckets " + training + "/" + training) < trainingAt,
                phases.toString());
        assertTrue(trainingAt < adaptiveAt, phases.toString());
        String last = phases.get(phases.size() - 1);
        assertTrue(last.startsWith("full-depth " + training + " buckets"), last);
        assertTrue(last.contains("adaptive " + (bucketsX * bucketsY - training) + " buckets"), last);
        // The samples view has a count for every pixel.
        model.setView(PreviewModel.View.SAMPLES);
        for (float v : model.viewValues()) {
            assertFalse(Float.isNaN(v));
        }

        boolean[] chosen = LearnBuckets.select(bucketsX, bucketsY, LearnBuckets.defaultShare(bucketsX, bucketsY));
        PixelInspector.Source source = renderer.inspectable(model);
        assertNotNull(source);
        int adaptiveNodes = 0;
        for (int by = 0; by < bucketsY; by++) {
            for (int bx = 0; bx < bucketsX; bx++) {
                // A pixel on the left sphere's edge row, in each bucket of the middle row.
                if (by != 1) {
                    continue;
                }
                PixelInspector.PixelReport report = PixelInspector.inspect(source, bx * 32 + 17, by * 32 + 20);
                assertEquals(model.samplesAt(bx * 32 + 17, by * 32 + 20), report.replayedSamples());
                boolean trainingBucket = chosen[bx + by * bucketsX];
                assertEquals(trainingBucket, report.policy().startsWith("full"), report.policy());
                for (PixelInspector.NodeReport n : report.nodes()) {
                    assertNotNull(n.modelOutput(), "the learned model's output");
                    if (trainingBucket) {
                        assertTrue(n.refined(), "a training bucket is rendered at full depth");
                    } else {
                        double cutoff = Double.parseDouble(report.policy().replaceAll(".*cutoff ([0-9.]+).*", "$1"));
                        assertEquals(n.modelOutput() >= cutoff, n.refined(), n.toString());
                        adaptiveNodes++;
                    }
                }
            }
        }
        assertTrue(adaptiveNodes > 0);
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
