package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.lass.testkit.Args.concat;

import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.io.JsonText;
import org.lass.scene.RenderSummary;
import org.lass.testkit.CliRun;
import org.lass.testkit.ProjectDir;

/**
 * The typed result of {@code lass render}: its text summary and its {@code --json} are formatted
 * from one {@link RenderResult} and carry the same values; {@code --json} prints only JSON, one
 * object a line (a frame each with {@code -anim}), that parses.
 */
class RenderResultTest {
    static final String GLASS = ProjectDir.resolve("scenes/glass.sc").toString();
    static final String EDGES = ProjectDir.resolve("scenes/edges.sc").toString();
    static final String[] SMALL = {"-resolution", "96", "64", "-aa", "0", "2", "-filter", "gaussian", "-bucket", "16",
        "hilbert", "-v", "0"};

    @TempDir
    Path folder;


    @SuppressWarnings("unchecked")
    static Map<String, Object> object(Map<String, Object> json, String field) {
        Object value = json.get(field);
        assertTrue(value instanceof Map, field + " is not an object: " + value);
        return (Map<String, Object>) value;
    }

    static double number(Map<String, Object> json, String field) {
        Object value = json.get(field);
        assertTrue(value instanceof Number, field + " is not a number: " + value);
        return ((Number) value).doubleValue();
    }

    @Test
    void jsonAndTextOfALearningRenderCarryTheSameValues() {
        Path full = folder.resolve("full.png");
        CliRun reference = CliRun.of(concat(new String[] {"render", GLASS, "--policy", "full", "-o", full.toString()},
            SMALL)).ok();
        Path model = folder.resolve("learned.model");
        Path image = folder.resolve("learned.png");
        CliRun run = CliRun.of(concat(new String[] {"render", GLASS, "--learn", "--learn-share", "0.25", "--cutoff", "0.4",
            "--save-model", model.toString(), "--reference", full.toString(), "-o", image.toString(), "--json"}, SMALL))
            .ok();
        RenderResult result = run.result();
        // Standard output is the JSON alone: one line, one object.
        List<String> lines = run.out().lines().toList();
        assertEquals(1, lines.size(), run.out());
        Map<String, Object> json = JsonText.readObject(lines.get(0));
        assertEquals(ResultJson.write(result), lines.get(0));
        RenderSummary text = SummaryText.of(result);

        assertEquals(GLASS, json.get("scene"));
        assertEquals(text.value("scene"), json.get("scene"));
        assertEquals(text.value("resolution"), (int) number(json, "width") + "x" + (int) number(json, "height"));
        Map<String, Object> samples = object(json, "samples");
        assertEquals(text.value("primary samples/pixel"), String.format(Locale.ROOT, "%.3f",
            number(samples, "primarySamplesPerPixel")));
        assertEquals(Long.parseLong(text.value("eye rays")), (long) number(samples, "eyeRays"));
        assertEquals(Long.parseLong(text.value("total rays")), (long) number(samples, "totalRays"));
        assertEquals(text.value("wall time"), String.format(Locale.ROOT, "%.3f s", number(json, "wallTimeNanos") / 1e9));
        // The eye rays are the image's pixels times the samples each took: more than one a pixel, at most full depth's.
        long eyeRays = result.samples().eyeRays();
        assertTrue(eyeRays > 96 * 64 && eyeRays <= reference.result().samples().eyeRays(), eyeRays + " eye rays");

        Map<String, Object> lass = object(json, "lass");
        assertEquals(String.format(Locale.ROOT, "%.3f", number(lass, "gridSamplesPerPixel")),
            text.value("grid samples/pixel"));
        assertTrue(text.value("policy").startsWith(lass.get("policy") + " (" + lass.get("model") + ", cutoff 0.4)"),
            text.value("policy"));
        assertEquals(0.4, number(lass, "cutoff"));
        Map<String, Object> learning = object(lass, "learning");
        assertEquals("LEARNED", learning.get("outcome"));
        Map<String, Object> patches = object(learning, "patches");
        assertTrue(text.value("full-depth patches").startsWith((int) number(patches, "count") + " of 8x8 pixels ("
            + String.format(Locale.ROOT, "%.2f", 100 * number(patches, "imageShare")) + "% of the image)"),
            text.value("full-depth patches"));
        assertEquals(result.lass().learning().patches().count(), (int) number(patches, "count"));
        Map<String, Object> buckets = object(learning, "buckets");
        assertTrue(text.value("buckets").startsWith((int) number(buckets, "count") + ", "), text.value("buckets"));
        Map<String, Object> training = object(learning, "training");
        assertTrue(text.value("training").contains(training.get("classifier") + " on "
            + (long) number(training, "instancesUsed") + " of " + (long) number(training, "instances") + " instances ("
            + (long) number(training, "refine") + " refine)"), text.value("training"));
        // A fixed --cutoff: the buckets render with the model, no match chooses one.
        assertNull(learning.get("match"));
        assertNull(text.value("quality match"));

        Map<String, Object> error = object(object(json, "reference"), "error");
        assertEquals(text.value("PSNR"), String.format(Locale.ROOT, "%.2f dB", number(error, "psnr")));
        assertEquals(text.value("RMSE"), String.format(Locale.ROOT, "%.6f", number(error, "rmse")));
        assertEquals(text.value("visible errors"), (long) number(error, "visibleErrorPixels")
            + " pixels (summed RGB error > 0.1)");
        // A learned render of this scene is close to full depth (measured 47 dB) but not equal to it.
        assertTrue(number(error, "psnr") > 40 && number(error, "psnr") < 100, text.format());

        Map<String, Object> files = object(json, "files");
        assertEquals(image.toString(), files.get("image"));
        assertEquals(text.value("output"), files.get("image"));
        assertEquals(model.toString(), files.get("model"));
        assertEquals(text.value("model"), files.get("model"));
        assertNull(files.get("heatmap"));
    }

    @Test
    void withoutJsonTheTextSummaryIsTheResultsFormatting() {
        Path stock = folder.resolve("stock.png");
        CliRun.of(concat(new String[] {"render", EDGES, "-o", stock.toString()}, SMALL)).ok();
        CliRun run = CliRun.of(concat(new String[] {"render", EDGES, "--policy", "contrast", "--reference",
            stock.toString(), "--heatmap", folder.resolve("h.png").toString()}, SMALL)).ok();
        assertEquals(SummaryText.of(run.result()).format(), run.out());
        // lass's contrast policy is Sunflow's rule: the image equals the stock render's.
        assertEquals(Double.POSITIVE_INFINITY, run.error().psnr());
        assertTrue(run.out().contains("PSNR:") && run.out().contains("inf dB"), run.out());
        // JSON has no infinity: an image equal to its reference has a null PSNR, as lass's other JSON.
        Map<String, Object> error = object(object(JsonText.readObject(ResultJson.write(run.result())), "reference"),
            "error");
        assertTrue(error.containsKey("psnr"));
        assertNull(error.get("psnr"));
        assertEquals(0.0, number(error, "rmse"));
        assertEquals(folder.resolve("h.png").toString(), run.result().files().heatmap());
    }

    @Test
    void sunflowsOwnSamplerHasNoSession() {
        CliRun run = CliRun.of(concat(new String[] {"render", EDGES, "--json"}, SMALL)).ok();
        Map<String, Object> json = JsonText.readObject(run.out().strip());
        assertTrue(json.containsKey("lass"));
        assertNull(json.get("lass"));
        assertNull(run.result().lass());
        assertEquals("bucket", json.get("sampler"));
        assertNull(object(json, "files").get("image"));
    }

    @Test
    void jsonOfAnAnimationIsOneLineAFrame() {
        String turntable = ProjectDir.resolve("scenes/turntable.java").toString();
        CliRun run = CliRun.of("render", turntable, "-resolution", "32", "24", "-aa", "0", "1", "-v", "0", "-anim", "2",
            "3", "--json").ok();
        List<String> lines = run.out().lines().toList();
        assertEquals(2, lines.size(), run.out());
        assertEquals(2, run.results().size());
        for (int i = 0; i < 2; i++) {
            Map<String, Object> frame = object(JsonText.readObject(lines.get(i)), "frame");
            assertEquals(2 + i, (int) number(frame, "frame"));
            assertEquals(2, (int) number(frame, "first"));
            assertEquals(3, (int) number(frame, "last"));
            assertEquals(new RenderResult.Frame(2 + i, 2, 3), run.results().get(i).frame());
        }
        assertEquals("2 of 2..3", SummaryText.of(run.results().get(0)).value("frame"));
    }
}
