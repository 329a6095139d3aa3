package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.stream.Stream;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.features.LabelKind;
import org.lass.model.ModelFile;
import org.lass.scene.SceneLoader;
import org.lass.sampling.Policies;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.testkit.ProjectDir;

/**
 * {@code render --store DIR}: a second render of the same set and settings hits (trains nothing and
 * renders what {@code --adaptive ENTRY --match} renders), another camera of the set hits, a changed
 * include, texture or setting misses, two renders writing one store at once leave one whole entry,
 * and an unusable entry is ignored with one line and replaced. Read from the typed results.
 */
class ModelStoreTest {
    static final Path TEAPOT = ProjectDir.resolve("scenes/gumbo_teapot.sc");
    static final Path SIDE = ProjectDir.resolve("scenes/gumbo_view_side.sc");
    static final Path TEXTURED = ProjectDir.resolve("scenes/include_textured.sc");
    /** Small renders whose learning is traced whole (a given share skips the probe's fallback). */
    static final double SHARE = 0.3;
    static final ImageSettings SMALL = Jobs.quiet().withThreads(2).withAntiAliasing(0, 2);
    static final ImageSettings GUMBO_SIZE = SMALL.withResolution(96, 64);

    @TempDir
    Path folder;

    /** {@code --learn --learn-share 0.3 --store STORE} of {@code scene} at {@code image}'s settings. */
    private static RenderJob learning(Path scene, ImageSettings image, Path store) {
        return RenderJob.of(scene).withImage(image).withPolicy(new PolicyChoice.Learn(null, SHARE, null))
            .withOutputs(Outputs.NONE.withStore(store));
    }

    /** {@link #learning} of {@code scene} at its own size, depths 0 to 2. */
    private static JobRun render(Path scene, Path store) {
        return JobRun.of(learning(scene, SMALL, store));
    }

    private static RenderResult.Stored stored(JobRun run) {
        RenderResult.Stored stored = run.session().stored();
        assertNotNull(stored, "no store in the result");
        return stored;
    }

    @Test
    void aSecondRenderHitsTrainsNothingAndRendersWhatTheStoredModelsMatchRenders() throws Exception {
        Path store = folder.resolve("store");
        RenderResult.Stored first = stored(JobRun.of(learning(TEAPOT, GUMBO_SIZE, store)
            .withOutputs(Outputs.NONE.withStore(store).withImage(folder.resolve("first.png")))));
        assertFalse(first.hit());
        assertTrue(first.written(), "the first render learned and wrote its model");
        assertTrue(Files.isRegularFile(Path.of(first.entry())));
        assertTrue(first.patches() > 0 && first.samples() > 0 && first.seconds() > 0);

        Path again = folder.resolve("again.png");
        JobRun second = JobRun.of(learning(TEAPOT, GUMBO_SIZE, store).withOutputs(Outputs.NONE.withStore(store)
            .withImage(again)));
        RenderResult.Stored hit = stored(second);
        assertTrue(hit.hit());
        assertFalse(hit.written());
        assertEquals(first.key(), hit.key());
        assertEquals(first.entry(), hit.entry());
        assertEquals(TEAPOT.toString(), hit.learnedOn());
        assertEquals(first.patches(), hit.patches(), "what the learning cost then, from the sidecar");
        assertNull(second.session().learning().training(), "a hit trains nothing");

        Path copy = folder.resolve("copy.model");
        Files.copy(Path.of(hit.entry()), copy);
        Path matched = folder.resolve("matched.png");
        JobRun match = JobRun.of(RenderJob.of(TEAPOT).withImage(GUMBO_SIZE)
            .withPolicy(new PolicyChoice.Match(copy, SHARE, null)).withOutputs(Jobs.writing(matched)));
        assertArrayEquals(Files.readAllBytes(matched), Files.readAllBytes(again));
        assertEquals(match.result().samples(), second.result().samples());
    }

    @Test
    void anotherCameraOfTheSameSetHits() throws Exception {
        // The two main files differ in their camera and comments only: their sets are one.
        assertEquals(SceneLoader.load(TEAPOT).set().hash(), SceneLoader.load(SIDE).set().hash());
        assertNotEquals(SceneLoader.load(TEXTURED).set().hash(), SceneLoader.load(TEAPOT).set().hash());
        Path store = folder.resolve("store");
        RenderResult.Stored first = stored(JobRun.of(learning(TEAPOT, GUMBO_SIZE, store)));
        assertTrue(first.written());
        JobRun side = JobRun.of(learning(SIDE, SMALL.withResolution(80, 48), store));
        RenderResult.Stored hit = stored(side);
        assertTrue(hit.hit(), "another view at another size of the same set");
        assertEquals(TEAPOT.toString(), hit.learnedOn());
        assertNull(side.session().learning().training());
    }

    @Test
    void aChangedIncludeTextureOrSettingMisses() throws Exception {
        Path scene = copyOfTexturedScene(folder.resolve("a"));
        Path store = folder.resolve("store");
        RenderResult.Stored first = stored(render(scene, store));
        assertFalse(first.hit());
        // A copy of the folder elsewhere is the same set: paths do not count, bytes do.
        assertEquals(SceneLoader.load(TEXTURED).set().hash(), SceneLoader.load(scene).set().hash());

        Path include = copyOfTexturedScene(folder.resolve("include"));
        Files.writeString(include.resolveSibling("include_part.sc"), "\n% one more line\n",
            java.nio.file.StandardOpenOption.APPEND);
        Path texture = copyOfTexturedScene(folder.resolve("texture"));
        Path checker = texture.resolveSibling("textures/checker.png");
        BufferedImage image = ImageIO.read(checker.toFile());
        image.setRGB(3, 5, image.getRGB(3, 5) ^ 0x000001);
        ImageIO.write(image, "png", checker.toFile());
        List<JobRun> misses = List.of(
            render(include, store),
            render(texture, store),
            JobRun.of(learning(scene, SMALL.withAntiAliasing(0, 1), store)),
            JobRun.of(learning(scene, Jobs.withSamples(SMALL, 2), store)),
            JobRun.of(learning(scene, SMALL, store).withLabels(new LabelSettings(LabelKind.MSE, null, null))));
        List<String> keys = new ArrayList<>(List.of(first.key()));
        for (JobRun miss : misses) {
            RenderResult.Stored s = stored(miss);
            assertFalse(s.hit(), miss.err());
            assertFalse(keys.contains(s.key()), "a key of its own");
            keys.add(s.key());
        }
        // And the unchanged scene still hits its own entry.
        assertTrue(stored(render(scene, store)).hit());
    }

    @Test
    void twoRendersWritingOneStoreAtOnceLeaveOneWholeEntry() throws Exception {
        Path scene = copyOfTexturedScene(folder.resolve("a"));
        Path store = folder.resolve("store");
        ExecutorService pool = Executors.newFixedThreadPool(2);
        try {
            List<Future<JobRun>> runs = new ArrayList<>();
            for (int i = 0; i < 2; i++) {
                runs.add(pool.submit(() -> render(scene, store)));
            }
            for (Future<JobRun> run : runs) {
                assertEquals(1, run.get().results().size());
            }
        } finally {
            pool.shutdown();
        }
        List<String> names;
        try (Stream<Path> files = Files.list(store)) {
            names = files.map(p -> p.getFileName().toString()).sorted().toList();
        }
        assertEquals(2, names.size(), "one model and its sidecar, no temporaries: " + names);
        assertTrue(names.get(0).endsWith(".json") && names.get(1).endsWith(".model"), names.toString());
        ModelFile model = ModelFile.load(store.resolve(names.get(1)));
        assertNotNull(model.backend(true));
        assertTrue(stored(render(scene, store)).hit());
    }

    @Test
    void aCorruptEntryIsIgnoredWithOneLineAndReplaced() throws Exception {
        Path scene = copyOfTexturedScene(folder.resolve("a"));
        Path store = folder.resolve("store");
        Path entry = Path.of(stored(render(scene, store)).entry());
        Files.write(entry, "not a model at all".getBytes(StandardCharsets.UTF_8));
        JobRun again = render(scene, store);
        RenderResult.Stored s = stored(again);
        assertFalse(s.hit());
        assertTrue(s.written());
        assertNotNull(s.ignored());
        List<String> lines = again.errLines().stream().filter(l -> l.startsWith("lass: store: ")).toList();
        assertEquals(1, lines.size(), again.err());
        assertTrue(lines.get(0).startsWith("lass: store: ignoring " + entry + ": "), lines.get(0));
        assertNotNull(ModelFile.load(entry).backend(true), "replaced by a whole model");
        assertTrue(stored(render(scene, store)).hit());
    }

    @Test
    void storeIsRefusedBesidePoliciesThatLearnNothing() {
        Path store = folder.resolve("store");
        List<PolicyChoice> cases = List.of(
            Jobs.policy(Policies.CONTRAST),
            new PolicyChoice.Train(folder.resolve("m.model"), null),
            new PolicyChoice.Learned(ProjectDir.resolve("models/edges-j48-t0.1.model"), null, null));
        for (PolicyChoice policy : cases) {
            String message = JobRun.usageError(RenderJob.of(TEXTURED).withPolicy(policy)
                .withOutputs(Outputs.NONE.withStore(store)));
            assertTrue(message.contains("--store"), message);
        }
        assertFalse(Files.exists(store));
    }

    /** include_textured.sc with its include and texture, copied into {@code dir}; the main file's copy. */
    private static Path copyOfTexturedScene(Path dir) throws Exception {
        Files.createDirectories(dir.resolve("textures"));
        Path scenes = ProjectDir.resolve("scenes");
        Files.copy(scenes.resolve("include_textured.sc"), dir.resolve("include_textured.sc"));
        Files.copy(scenes.resolve("include_part.sc"), dir.resolve("include_part.sc"));
        Files.copy(scenes.resolve("textures/checker.png"), dir.resolve("textures/checker.png"));
        return dir.resolve("include_textured.sc");
    }
}
