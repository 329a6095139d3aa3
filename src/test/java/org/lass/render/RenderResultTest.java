package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.io.JsonText;
import org.lass.sampling.Policies;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;

/**
 * The typed result of a render and its JSON ({@link ResultJson}, what {@code --json} prints): the JSON
 * carries the result's values, parses, and says null where the result has no section. What the
 * command line prints of it: {@code cli.MainTest}; the summary's wording: {@link SummaryTextTest}.
 */
class RenderResultTest {
    static final RenderJob GLASS = Jobs.of("glass.sc");
    static final RenderJob EDGES = Jobs.of("edges.sc");
    static final ImageSettings SMALL = Jobs.image(96, 64, 0, 2).withFilter("gaussian").withBucket(16, "hilbert");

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
    void jsonOfALearningRenderCarriesTheResultsValues() {
        Path full = folder.resolve("full.png");
        JobRun reference = JobRun.of(GLASS.withImage(SMALL).withPolicy(Jobs.policy(Policies.FULL))
            .withOutputs(Jobs.writing(full)));
        Path model = folder.resolve("learned.model");
        Path image = folder.resolve("learned.png");
        JobRun run = JobRun.of(GLASS.withImage(SMALL).withPolicy(new PolicyChoice.Learn(0.4, 0.25, null))
            .withOutputs(new Outputs(image, null, full, model, null)));
        RenderResult result = run.result();
        String line = ResultJson.write(result);
        assertEquals(1, line.lines().count(), line);
        Map<String, Object> json = JsonText.readObject(line);

        assertEquals(GLASS.scene().toString(), json.get("scene"));
        assertEquals(result.scene(), json.get("scene"));
        assertEquals(List.of(96, 64), List.of((int) number(json, "width"), (int) number(json, "height")));
        assertEquals(List.of(result.width(), result.height()), List.of(96, 64));
        Map<String, Object> samples = object(json, "samples");
        assertEquals(result.samples().primarySamplesPerPixel(), number(samples, "primarySamplesPerPixel"));
        assertEquals(result.samples().eyeRays(), (long) number(samples, "eyeRays"));
        assertEquals(result.samples().totalRays(), (long) number(samples, "totalRays"));
        assertEquals(result.wallTimeNanos(), (long) number(json, "wallTimeNanos"));
        // The eye rays are the image's pixels times the samples each took: more than one a pixel, at most full depth's.
        long eyeRays = result.samples().eyeRays();
        assertTrue(eyeRays > 96 * 64 && eyeRays <= reference.result().samples().eyeRays(), eyeRays + " eye rays");

        Map<String, Object> lass = object(json, "lass");
        assertEquals(result.lass().gridSamplesPerPixel(), number(lass, "gridSamplesPerPixel"));
        assertEquals(result.lass().policy(), lass.get("policy"));
        assertEquals(result.lass().model(), lass.get("model"));
        assertNotNull(result.lass().model(), "a model decides");
        assertEquals(0.4, number(lass, "cutoff"));
        assertEquals(0.4, result.lass().cutoff());
        Map<String, Object> learning = object(lass, "learning");
        assertEquals("LEARNED", learning.get("outcome"));
        assertEquals(RenderResult.Outcome.LEARNED, result.lass().learning().outcome());
        Map<String, Object> patches = object(learning, "patches");
        RenderResult.Patches typedPatches = result.lass().learning().patches();
        assertEquals(typedPatches.count(), (int) number(patches, "count"));
        assertEquals(8, typedPatches.side(), "patches of 8x8 pixels");
        assertEquals(typedPatches.imageShare(), number(patches, "imageShare"));
        assertTrue(typedPatches.count() > 0 && typedPatches.imageShare() > 0 && typedPatches.imageShare() <= 0.25 + 1e-9,
            typedPatches.toString());
        Map<String, Object> buckets = object(learning, "buckets");
        assertEquals(result.lass().learning().buckets().count(), (int) number(buckets, "count"));
        Map<String, Object> training = object(learning, "training");
        RenderResult.Training typedTraining = result.lass().learning().training();
        assertEquals(typedTraining.classifier(), training.get("classifier"));
        assertEquals(typedTraining.instancesUsed(), (long) number(training, "instancesUsed"));
        assertEquals(typedTraining.instances(), (long) number(training, "instances"));
        assertEquals(typedTraining.refine(), (long) number(training, "refine"));
        assertTrue(typedTraining.refine() > 0 && typedTraining.instancesUsed() <= typedTraining.instances(),
            typedTraining.toString());
        // A fixed cutoff: the buckets render with the model, no match chooses one.
        assertNull(learning.get("match"));
        assertNull(result.lass().learning().match());

        Map<String, Object> error = object(object(json, "reference"), "error");
        assertEquals(run.error().psnr(), number(error, "psnr"));
        assertEquals(run.error().rmse(), number(error, "rmse"));
        assertEquals(run.error().visibleErrorPixels(), (long) number(error, "visibleErrorPixels"));
        // A learned render of this scene is close to full depth (measured 47 dB) but not equal to it.
        assertTrue(number(error, "psnr") > 40 && number(error, "psnr") < 100, result.toString());

        Map<String, Object> files = object(json, "files");
        assertEquals(image.toString(), files.get("image"));
        assertEquals(image.toString(), result.files().image());
        assertEquals(model.toString(), files.get("model"));
        assertEquals(model.toString(), result.files().model());
        assertNull(files.get("heatmap"));
        assertEquals(result, JsonText.read(line, RenderResult.class), "the JSON reads back into the same result");
    }

    @Test
    void lassContrastEqualsItsReferenceAndJsonHasNoInfinity() {
        Path stock = folder.resolve("stock.png");
        JobRun.of(EDGES.withImage(SMALL).withOutputs(Jobs.writing(stock))).result();
        JobRun run = JobRun.of(EDGES.withImage(SMALL).withPolicy(Jobs.policy(Policies.CONTRAST))
            .withOutputs(Outputs.NONE.withReference(stock).withHeatmap(folder.resolve("h.png"))));
        // lass's contrast policy is Sunflow's rule: the image equals the stock render's.
        assertEquals(Double.POSITIVE_INFINITY, run.error().psnr());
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
        JobRun run = JobRun.of(EDGES.withImage(SMALL));
        Map<String, Object> json = JsonText.readObject(ResultJson.write(run.result()));
        assertTrue(json.containsKey("lass"));
        assertNull(json.get("lass"));
        assertNull(run.result().lass());
        assertEquals("bucket", json.get("sampler"));
        assertNull(object(json, "files").get("image"));
    }

    @Test
    void eachFrameOfAnAnimationHasItsOwnResult() {
        JobRun run = JobRun.of(Jobs.of("turntable.java").withImage(Jobs.image(32, 24, 0, 1))
            .withFrames(new RenderJob.Frames(2, 3)));
        assertEquals(2, run.results().size());
        for (int i = 0; i < 2; i++) {
            Map<String, Object> frame = object(JsonText.readObject(ResultJson.write(run.results().get(i))), "frame");
            assertEquals(2 + i, (int) number(frame, "frame"));
            assertEquals(2, (int) number(frame, "first"));
            assertEquals(3, (int) number(frame, "last"));
            assertEquals(new RenderResult.Frame(2 + i, 2, 3), run.results().get(i).frame());
        }
    }
}
