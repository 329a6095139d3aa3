package org.lass.spark;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.io.JsonText;
import org.lass.learning.LearnBudget;
import org.lass.model.ModelFile;
import org.lass.render.ImageSettings;
import org.lass.render.Outputs;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.render.RenderResult;
import org.lass.render.ResultJson;
import org.lass.render.SparkResult;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.testkit.ProjectDir;

/**
 * {@code lass spark --learn --store DIR} on a real Spark in local mode (issue 32: the learn-once path
 * "locally and on Spark"): the driver looks the store up with the local render's key, a miss writes
 * its entry, a later Spark run hits it and traces only the probe's patches (the stored cutoff checked
 * on them, nothing trained), and its image is the bytes of a local {@code render --store} hit on the
 * same entry; an entry written locally serves Spark and one written on Spark serves a local render; a
 * changed scene misses. Read from the typed results (the spark part's {@code stored}) and the JSON.
 * gumbo_teapot learns at 160x90 with a given share (traced whole), the side view hits at the default
 * share, as in {@code render.StoreHitTest}.
 */
class SparkStoreTest {
    static final Path TEAPOT = ProjectDir.resolve("scenes/gumbo_teapot.sc");
    static final Path SIDE = ProjectDir.resolve("scenes/gumbo_view_side.sc");
    static final ImageSettings SMALL = Jobs.quiet().withAntiAliasing(0, 2).withResolution(160, 90);
    static final String MASTER = "local[2]";

    @TempDir
    static Path folder;
    /** The store a Spark miss filled, and what that run gave. */
    static Path sparkStore;
    static JobRun sparkMiss;
    /** The store a local miss of the same scene and settings filled, and what that render gave. */
    static Path localStore;
    static JobRun localMiss;

    /** {@code --learn [--learn-share S] --store DIR} of {@code scene}, writing {@code image} when given. */
    static RenderJob learning(Path scene, ImageSettings settings, Path store, Double share, Path image) {
        return RenderJob.of(scene).withImage(settings).withPolicy(new PolicyChoice.Learn(null, share, null))
            .withOutputs(Outputs.NONE.withStore(store).withImage(image));
    }

    /** The first invocations: gumbo_teapot learns and stores its model, once on Spark and once locally. */
    @BeforeAll
    static void firstInvocations() {
        sparkStore = folder.resolve("spark-store");
        sparkMiss = SparkRuns.run(learning(TEAPOT, SMALL, sparkStore, 0.3, folder.resolve("miss-spark.png")), MASTER);
        localStore = folder.resolve("local-store");
        localMiss = JobRun.of(learning(TEAPOT, SMALL.withThreads(2), localStore, 0.3, folder.resolve("miss-local.png")));
    }

    @Test
    void aSparkMissWritesTheLocalKeysEntryWithWhatItsLearningCost() throws Exception {
        RenderResult.Stored s = sparkMiss.spark().stored();
        assertNotNull(s, "a store in the spark part: " + sparkMiss.out());
        assertFalse(s.hit());
        assertTrue(s.written(), sparkMiss.err());
        assertNull(s.ignored());
        Path entry = Path.of(s.entry());
        assertEquals(sparkStore.resolve(s.key() + ".model"), entry);
        assertTrue(Files.isRegularFile(entry) && Files.isRegularFile(sparkStore.resolve(s.key() + ".json")));
        ModelFile model = ModelFile.load(entry);
        assertEquals(TEAPOT.toString(), s.learnedOn());
        assertEquals(RenderResult.Outcome.LEARNED.name(), s.outcome());
        // What the sidecar says the learning cost is the driver's learning: its patches, on the driver.
        SparkResult.DriverLearning learning = sparkMiss.spark().learning();
        assertEquals(learning.patches(), s.patches());
        assertTrue(s.seconds() > 0 && s.samples() > 0, s.toString());
        assertEquals(learning.cutoff(), model.labels().cutoff(), "the entry keeps the cutoff the buckets rendered at");

        // The same key as a local render of the scene and settings, the same learning, the same model.
        RenderResult.Stored local = localMiss.session().stored();
        assertTrue(local.written(), localMiss.err());
        assertEquals(local.key(), s.key());
        assertEquals(local.patches(), s.patches());
        assertEquals(local.samples(), s.samples());
        assertEquals(ModelFile.load(Path.of(local.entry())).labels().cutoff(), model.labels().cutoff());
        assertArrayEquals(Files.readAllBytes(folder.resolve("miss-local.png")),
            Files.readAllBytes(folder.resolve("miss-spark.png")), "a spark miss renders as a local miss");
    }

    @Test
    void aSecondSparkRunHitsTracesOnlyTheProbeAndRendersTheBytesOfALocalHit() throws Exception {
        Path sparkImage = folder.resolve("hit-spark.png");
        JobRun hit = SparkRuns.run(learning(SIDE, SMALL, sparkStore, null, sparkImage), MASTER);
        RenderResult.Stored s = hit.spark().stored();
        assertNotNull(s, hit.out());
        assertTrue(s.hit(), hit.err());
        assertFalse(s.written(), "a hit writes nothing");
        RenderResult.Stored written = sparkMiss.spark().stored();
        assertEquals(written.entry(), s.entry());
        assertEquals(TEAPOT.toString(), s.learnedOn(), "where it was learned");
        assertEquals(written.learnedAt(), s.learnedAt());
        assertEquals(written.patches(), s.patches(), "what it cost then");
        assertEquals(written.samples(), s.samples());
        // The stored cutoff checked on the probe's patches and kept: the driver traced those and nothing else.
        RenderResult.CutoffCheck check = s.check();
        assertNotNull(check, "a hit at the default share checks the stored cutoff");
        assertTrue(check.kept(), check.toString());
        assertEquals(LearnBudget.PROBE, check.patches());
        SparkResult.DriverLearning learning = hit.spark().learning();
        assertEquals(LearnBudget.PROBE, learning.patches(), "no training patch, only the probe's");
        assertEquals(RenderResult.Outcome.LEARNED, learning.outcome());
        assertEquals(check.cutoff(), learning.cutoff(), "the buckets render at the stored cutoff");
        assertEquals(ModelFile.load(Path.of(s.entry())).labels().cutoff(), check.cutoff());

        // A local render --store hit on the same entry and settings: the same check, the same bytes.
        Path localImage = folder.resolve("hit-local.png");
        JobRun local = JobRun.of(learning(SIDE, SMALL.withThreads(2), sparkStore, null, localImage));
        RenderResult.Stored l = local.session().stored();
        assertTrue(l.hit(), "an entry written on Spark serves a local render");
        assertEquals(s.entry(), l.entry());
        assertEquals(l.check(), s.check(), "the probe's figures to the last bit");
        assertNull(local.session().learning().training());
        assertEquals(local.session().learning().patches().count(), learning.patches());
        assertArrayEquals(Files.readAllBytes(localImage), Files.readAllBytes(sparkImage),
            "a spark store hit differs from a local one");
        assertEquals(local.result().samples().eyeRays(), hit.result().samples().eyeRays());

        // --json says which entry, where it was learned and what it cost, in the spark part.
        Map<String, Object> json = JsonText.readObject(ResultJson.write(hit.result()));
        @SuppressWarnings("unchecked")
        Map<String, Object> stored = (Map<String, Object>) ((Map<String, Object>) json.get("spark")).get("stored");
        assertEquals(Boolean.TRUE, stored.get("hit"));
        assertEquals(s.entry(), stored.get("entry"));
        assertEquals(TEAPOT.toString(), stored.get("learnedOn"));
        assertEquals(s.patches(), ((Number) stored.get("patches")).intValue());
    }

    @Test
    void anEntryALocalRenderWroteServesSpark() throws Exception {
        Path image = folder.resolve("hit-of-local.png");
        JobRun hit = SparkRuns.run(learning(SIDE, SMALL, localStore, null, image), MASTER);
        RenderResult.Stored s = hit.spark().stored();
        RenderResult.Stored written = localMiss.session().stored();
        assertTrue(s.hit(), hit.err());
        assertEquals(written.entry(), s.entry());
        assertEquals(written.learnedAt(), s.learnedAt());
        assertTrue(s.check() != null && s.check().kept(), String.valueOf(s.check()));
        assertEquals(LearnBudget.PROBE, hit.spark().learning().patches());
        // And renders what a local hit of that entry renders.
        Path localImage = folder.resolve("local-hit-of-local.png");
        JobRun local = JobRun.of(learning(SIDE, SMALL.withThreads(2), localStore, null, localImage));
        assertEquals(s.check(), local.session().stored().check());
        assertArrayEquals(Files.readAllBytes(localImage), Files.readAllBytes(image));
    }

    @Test
    void theOtherModesALocalStoreTakesHitOnSparkAsLocally() throws Exception {
        // --learn --cutoff C: the stored model at C, nothing traced on the driver; --quality DB: the stored
        // model matched on the render's own patches, then the waves, a stage each, as a local hit renders them.
        PolicyChoice cutoff = new PolicyChoice.Learn(0.5, null, null);
        PolicyChoice quality = new PolicyChoice.Stock().withQuality(38.0);
        for (PolicyChoice policy : java.util.List.of(cutoff, quality)) {
            String name = policy == cutoff ? "cutoff" : "quality";
            Path sparkImage = folder.resolve(name + "-spark.png");
            Path localImage = folder.resolve(name + "-local.png");
            Path sparkSaved = folder.resolve(name + "-spark.model");
            Path localSaved = folder.resolve(name + "-local.model");
            JobRun hit = SparkRuns.run(RenderJob.of(SIDE).withImage(SMALL).withPolicy(policy)
                .withOutputs(new Outputs(sparkImage, null, null, sparkSaved, null, sparkStore)), MASTER);
            JobRun local = JobRun.of(RenderJob.of(SIDE).withImage(SMALL.withThreads(2)).withPolicy(policy)
                .withOutputs(new Outputs(localImage, null, null, localSaved, null, sparkStore)));
            // --save-model as locally: the matched model with --quality, nothing with a given cutoff (nothing learned).
            assertEquals(Files.exists(localSaved), Files.exists(sparkSaved), name);
            assertEquals(policy == quality, Files.exists(sparkSaved), name);
            RenderResult.Stored s = hit.spark().stored();
            assertTrue(s.hit(), name + ": " + hit.err());
            assertFalse(s.written());
            assertEquals(local.session().stored(), s, name + ": the store's part as the local render's");
            assertNull(s.check(), name + ": no check of the stored cutoff with a cutoff or a target given");
            assertArrayEquals(Files.readAllBytes(localImage), Files.readAllBytes(sparkImage), name + " differs");
            SparkResult.DriverLearning learning = hit.spark().learning();
            assertEquals(local.session().cutoff(), learning.cutoff(), name);
            if (policy == cutoff) {
                assertEquals(0, learning.patches(), "a given cutoff traces nothing on the driver");
                assertEquals(0.5, learning.cutoff());
            } else {
                assertEquals(local.session().learning().patches().count(), learning.patches());
                assertEquals(local.session().learning().quality(), learning.quality());
                assertFalse(learning.waves().isEmpty());
            }
        }
    }

    @Test
    void aStoredCutoffTheProbeRefusesGoesOnAsALocalHitDoes() throws Exception {
        // The entry's cutoff set to 1 (nearly no node refines): the driver's probe refuses it, and the
        // render goes on as the local one does (more patches and a match, or the rule), to the same bytes.
        Path dir = Files.createDirectories(folder.resolve("off"));
        RenderResult.Stored written = sparkMiss.spark().stored();
        Path entry = dir.resolve(Path.of(written.entry()).getFileName());
        Files.copy(Path.of(written.entry()).resolveSibling(written.key() + ".json"), dir.resolve(written.key() + ".json"));
        ModelFile m = ModelFile.load(Path.of(written.entry()));
        ModelFile.of(m.classifier(), m.header(), m.info().toBuilder().cutoff(1.0).build()).save(entry);
        Path sparkImage = folder.resolve("off-spark.png");
        Path localImage = folder.resolve("off-local.png");
        JobRun hit = SparkRuns.run(learning(SIDE, SMALL, dir, null, sparkImage), MASTER);
        JobRun local = JobRun.of(learning(SIDE, SMALL.withThreads(2), dir, null, localImage));
        RenderResult.Stored s = hit.spark().stored();
        assertTrue(s.hit(), hit.err());
        assertFalse(s.check().kept(), s.check().toString());
        assertEquals(local.session().stored(), s);
        SparkResult.DriverLearning learning = hit.spark().learning();
        RenderResult.Learning l = local.session().learning();
        assertEquals(l.outcome(), learning.outcome());
        assertEquals(l.patches().count(), learning.patches());
        assertTrue(learning.patches() > LearnBudget.PROBE || learning.outcome() == RenderResult.Outcome.RULE_BY_PROBE,
            learning.toString());
        assertArrayEquals(Files.readAllBytes(localImage), Files.readAllBytes(sparkImage));
    }

    @Test
    void aChangedSceneMissesOnSpark() throws Exception {
        // A copy of the set with one shader's colour changed; tiny, as the key does not hold the resolution
        // (at 64x36 the probe's first patches send the buckets to the rule: nothing is learned or stored).
        Path dir = Files.createDirectories(folder.resolve("changed"));
        Files.copy(TEAPOT, dir.resolve("gumbo_teapot.sc"));
        String part = Files.readString(TEAPOT.resolveSibling("gumbo_part.sc"));
        String changed = part.replace("name red_shiny type shiny diff 0.75 0.08 0.06",
            "name red_shiny type shiny diff 0.74 0.08 0.06");
        assertNotEquals(part, changed);
        Files.writeString(dir.resolve("gumbo_part.sc"), changed);
        JobRun miss = SparkRuns.run(learning(dir.resolve("gumbo_teapot.sc"), SMALL.withResolution(64, 36), sparkStore,
            null, folder.resolve("changed.png")), MASTER);
        RenderResult.Stored s = miss.spark().stored();
        assertNotNull(s, miss.out());
        assertFalse(s.hit(), "a changed shader misses");
        assertNotEquals(sparkMiss.spark().stored().key(), s.key());
        assertNull(s.ignored(), "no entry at its key to ignore");
        assertEquals(RenderResult.Outcome.RULE_BY_PROBE, miss.spark().learning().outcome());
        assertFalse(s.written(), "no model learned, none stored");
        assertFalse(Files.exists(Path.of(s.entry())));
    }
}
