package org.lass.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.lass.io.Sha256;
import org.lass.testkit.ProjectDir;

class SceneLoaderTest {
    static final Path PROJECT = ProjectDir.path();
    static final Path SCENES = PROJECT.resolve("scenes");
    static final Path BROKEN = PROJECT.resolve("src/test/resources/scenes");

    @BeforeAll
    static void quiet() {
        SunflowLog.install().verbosity(0);
    }

    @Test
    void loadsAnScFileWithItsSettingsAndHash() throws Exception {
        Path file = SCENES.resolve("edges.sc");
        LoadedScene scene = SceneLoader.load(file);
        String expected = Sha256.hex(Files.readAllBytes(file));
        assertEquals(expected, scene.contentHash());
        assertEquals(file, scene.file());
        SceneSettings settings = scene.settings();
        assertEquals(64, settings.width());
        assertEquals(48, settings.height());
        assertEquals(2, settings.aaMax());
        assertNotNull(scene.api().lookupGeometry("quad"));
    }

    @Test
    void loadsAJavaSceneScriptThatRenders() {
        LoadedScene scene = SceneLoader.load(SCENES.resolve("spheres.java"));
        scene.apply(new RenderOptions().resolution(32, 24).threads(1));
        CapturingDisplay display = new CapturingDisplay();
        RenderStats stats = Renderer.render(scene, display);
        assertEquals(32, display.width());
        assertEquals(32L * 24, stats.pixels());
        assertTrue(stats.eyeRays() >= stats.pixels(), "at least one eye ray per pixel");
        float brightest = 0;
        for (float value : display.rgbPixels()) {
            brightest = Math.max(brightest, value);
        }
        assertTrue(brightest > 0.05f, "the spheres are lit, brightest " + brightest);
    }

    @Test
    void includesFilesFromTheScenesFolder() {
        LoadedScene scene = SceneLoader.load(SCENES.resolve("include_main.sc"));
        assertNotNull(scene.api().lookupGeometry("left"), "geometry from include_part.sc");
        assertNotNull(scene.api().lookupGeometry("right"));
    }

    @Test
    void compileErrorNamesFileLineAndColumn() {
        SceneException e = assertThrows(SceneException.class, () -> SceneLoader.load(BROKEN.resolve("bad.java")));
        assertTrue(e.getMessage().contains("bad.java"), e.getMessage());
        assertTrue(e.getMessage().contains("line 5, column 5"), e.getMessage());
        assertTrue(e.getMessage().contains("noSuchMethod"), e.getMessage());
    }

    @Test
    void exceptionInBuildNamesFileAndLine() {
        SceneException e = assertThrows(SceneException.class, () -> SceneLoader.load(BROKEN.resolve("throws.java")));
        assertTrue(e.getMessage().contains("throws.java"), e.getMessage());
        assertTrue(e.getMessage().contains("scene script gave up"), e.getMessage());
        assertTrue(e.getMessage().contains("line 4"), e.getMessage());
    }

    @Test
    void parseErrorNamesProblemAndLine() {
        SceneException e = assertThrows(SceneException.class, () -> SceneLoader.load(BROKEN.resolve("malformed.sc")));
        assertTrue(e.getMessage().contains("malformed.sc, line 6"), e.getMessage());
        assertTrue(e.getMessage().contains("Expecting } found light"), e.getMessage());
        assertTrue(!e.getMessage().contains("\n"), "one line");
    }

    @Test
    void missingFileIsAClearError() {
        SceneException e = assertThrows(SceneException.class, () -> SceneLoader.load(BROKEN.resolve("nothing_here.sc")));
        assertTrue(e.getMessage().startsWith("scene file not found"), e.getMessage());
        assertTrue(e.getMessage().contains("nothing_here.sc"), e.getMessage());
    }

    @Test
    void missingIncludeNamesIncludeAndLine() {
        SceneException e = assertThrows(SceneException.class,
                () -> SceneLoader.load(BROKEN.resolve("missing_include.sc")));
        assertTrue(e.getMessage().contains("no_such_part.sc"), e.getMessage());
        assertTrue(e.getMessage().contains("missing_include.sc, line 4"), e.getMessage());
    }

    @Test
    void missingTextureNamesTextureAndLine() {
        SceneException e = assertThrows(SceneException.class,
                () -> SceneLoader.load(BROKEN.resolve("missing_texture.sc")));
        assertTrue(e.getMessage().contains("no_such_texture.png"), e.getMessage());
        assertTrue(e.getMessage().contains("missing_texture.sc, line 5"), e.getMessage());
    }

    @Test
    void unknownSceneTypeIsRejected() throws Exception {
        Path text = Files.createTempFile("scene", ".txt");
        try {
            SceneException e = assertThrows(SceneException.class, () -> SceneLoader.load(text));
            assertTrue(e.getMessage().contains("expected .sc"), e.getMessage());
        } finally {
            Files.delete(text);
        }
    }

    @Test
    void badOptionValuesAreRejectedWithTheValidNames() {
        RenderOptionException sampler = assertThrows(RenderOptionException.class,
                () -> new RenderOptions().sampler("nope").validate());
        assertTrue(sampler.getMessage().contains("bucket"), sampler.getMessage());
        RenderOptionException filter = assertThrows(RenderOptionException.class,
                () -> new RenderOptions().filter("blurry").validate());
        assertTrue(filter.getMessage().contains("gaussian"), filter.getMessage());
        assertThrows(RenderOptionException.class, () -> new RenderOptions().resolution(0, 10).validate());
        assertThrows(RenderOptionException.class, () -> new RenderOptions().resolution(10, 16385).validate());
        assertThrows(RenderOptionException.class, () -> new RenderOptions().antiAliasing(2, 1).validate());
        assertThrows(RenderOptionException.class, () -> new RenderOptions().bucket(32, "sideways").validate());
    }

    @Test
    void overridesReachSunflowsOptions() {
        LoadedScene scene = SceneLoader.load(SCENES.resolve("edges.sc"));
        scene.apply(new RenderOptions().resolution(40, 30).antiAliasing(-1, 1).contrast(0.25f)
                .filter("gaussian").sampler("bucket").bucket(16, "row").threads(1).samples(2));
        SceneSettings s = scene.settings();
        assertEquals(40, s.width());
        assertEquals(30, s.height());
        assertEquals(-1, s.aaMin());
        assertEquals(1, s.aaMax());
        assertEquals(0.25f, s.contrast());
        assertEquals("gaussian", s.filter());
        assertEquals(16, s.bucketSize());
        assertEquals("row", s.bucketOrder());
        assertEquals(1, s.threads());
        assertEquals(2, s.samples());
    }
}
