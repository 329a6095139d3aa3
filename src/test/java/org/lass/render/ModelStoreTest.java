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
import org.lass.model.ModelFile;
import org.lass.scene.SceneLoader;
import org.lass.testkit.CliRun;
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
    static final List<String> SMALL = List.of("-threads", "2", "-v", "0", "--learn-share", "0.3");
    static final List<String> GUMBO_SIZE = List.of("-resolution", "96", "64");

    @TempDir
    Path folder;

    private static CliRun render(Path scene, List<String> size, Path store, Path image, String... more) {
        List<String> args = new ArrayList<>(List.of("render", scene.toString()));
        args.addAll(size);
        args.addAll(SMALL);
        if (!List.of(more).contains("-aa")) {
            args.addAll(List.of("-aa", "0", "2"));
        }
        if (store != null) {
            args.addAll(List.of("--learn", "--store", store.toString()));
        }
        if (image != null) {
            args.addAll(List.of("-o", image.toString()));
        }
        args.addAll(List.of(more));
        CliRun run = CliRun.of(args.toArray(String[]::new));
        assertEquals(0, run.code(), run.err());
        return run;
    }

    private static RenderResult.Stored stored(CliRun run) {
        RenderResult.Stored stored = run.session().stored();
        assertNotNull(stored, "no store in the result");
        return stored;
    }

    @Test
    void aSecondRenderHitsTrainsNothingAndRendersWhatTheStoredModelsMatchRenders() throws Exception {
        Path store = folder.resolve("store");
        RenderResult.Stored first = stored(render(TEAPOT, GUMBO_SIZE, store, folder.resolve("first.png")));
        assertFalse(first.hit());
        assertTrue(first.written(), "the first render learned and wrote its model");
        assertTrue(Files.isRegularFile(Path.of(first.entry())));
        assertTrue(first.patches() > 0 && first.samples() > 0 && first.seconds() > 0);

        Path again = folder.resolve("again.png");
        CliRun second = render(TEAPOT, GUMBO_SIZE, store, again);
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
        CliRun match = render(TEAPOT, GUMBO_SIZE, null, matched, "--adaptive", copy.toString(), "--match");
        assertArrayEquals(Files.readAllBytes(matched), Files.readAllBytes(again));
        assertEquals(match.result().samples(), second.result().samples());
    }

    @Test
    void anotherCameraOfTheSameSetHits() throws Exception {
        // The two main files differ in their camera and comments only: their sets are one.
        assertEquals(SceneLoader.load(TEAPOT).set().hash(), SceneLoader.load(SIDE).set().hash());
        assertNotEquals(SceneLoader.load(TEXTURED).set().hash(), SceneLoader.load(TEAPOT).set().hash());
        Path store = folder.resolve("store");
        RenderResult.Stored first = stored(render(TEAPOT, GUMBO_SIZE, store, null));
        assertTrue(first.written());
        CliRun side = render(SIDE, List.of("-resolution", "80", "48"), store, null);
        RenderResult.Stored hit = stored(side);
        assertTrue(hit.hit(), "another view at another size of the same set");
        assertEquals(TEAPOT.toString(), hit.learnedOn());
        assertNull(side.session().learning().training());
    }

    @Test
    void aChangedIncludeTextureOrSettingMisses() throws Exception {
        Path scene = copyOfTexturedScene(folder.resolve("a"));
        Path store = folder.resolve("store");
        RenderResult.Stored first = stored(render(scene, List.of(), store, null));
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
        List<CliRun> misses = List.of(
            render(include, List.of(), store, null),
            render(texture, List.of(), store, null),
            render(scene, List.of(), store, null, "-aa", "0", "1"),
            render(scene, List.of(), store, null, "-samples", "2"),
            render(scene, List.of(), store, null, "--label", "mse"));
        List<String> keys = new ArrayList<>(List.of(first.key()));
        for (CliRun miss : misses) {
            RenderResult.Stored s = stored(miss);
            assertFalse(s.hit(), miss.err());
            assertFalse(keys.contains(s.key()), "a key of its own");
            keys.add(s.key());
        }
        // And the unchanged scene still hits its own entry.
        assertTrue(stored(render(scene, List.of(), store, null)).hit());
    }

    @Test
    void twoRendersWritingOneStoreAtOnceLeaveOneWholeEntry() throws Exception {
        Path scene = copyOfTexturedScene(folder.resolve("a"));
        Path store = folder.resolve("store");
        ExecutorService pool = Executors.newFixedThreadPool(2);
        try {
            List<Future<CliRun>> runs = new ArrayList<>();
            for (int i = 0; i < 2; i++) {
                runs.add(pool.submit(() -> render(scene, List.of(), store, null)));
            }
            for (Future<CliRun> run : runs) {
                assertEquals(0, run.get().code());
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
        assertTrue(stored(render(scene, List.of(), store, null)).hit());
    }

    @Test
    void aCorruptEntryIsIgnoredWithOneLineAndReplaced() throws Exception {
        Path scene = copyOfTexturedScene(folder.resolve("a"));
        Path store = folder.resolve("store");
        Path entry = Path.of(stored(render(scene, List.of(), store, null)).entry());
        Files.write(entry, "not a model at all".getBytes(StandardCharsets.UTF_8));
        CliRun again = render(scene, List.of(), store, null);
        RenderResult.Stored s = stored(again);
        assertFalse(s.hit());
        assertTrue(s.written());
        assertNotNull(s.ignored());
        List<String> lines = again.errLines().stream().filter(l -> l.startsWith("lass: store: ")).toList();
        assertEquals(1, lines.size(), again.err());
        assertTrue(lines.get(0).startsWith("lass: store: ignoring " + entry + ": "), lines.get(0));
        assertNotNull(ModelFile.load(entry).backend(true), "replaced by a whole model");
        assertTrue(stored(render(scene, List.of(), store, null)).hit());
    }

    @Test
    void storeIsRefusedBesidePoliciesThatLearnNothing() {
        Path store = folder.resolve("store");
        String[][] cases = {
            {"--policy", "contrast"},
            {"--train", folder.resolve("m.model").toString()},
            {"--adaptive", ProjectDir.resolve("models/edges-j48-t0.1.model").toString()},
        };
        for (String[] flags : cases) {
            List<String> args = new ArrayList<>(List.of("render", TEXTURED.toString(), "--store", store.toString()));
            args.addAll(List.of(flags));
            CliRun run = CliRun.of(args.toArray(String[]::new));
            assertEquals(2, run.code(), run.err());
            assertTrue(run.errorLine().contains("--store"), run.err());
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
