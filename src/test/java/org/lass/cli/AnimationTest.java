package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.lass.testkit.Args.concat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.render.RenderResult;
import org.lass.testkit.CliRun;

/**
 * {@code render -anim START END}: one image per frame under Sunflow's names, each frame the image
 * of that frame rendered alone, frame 1 of the turntable the view of the scene it orbits, and
 * {@code --learn} learning on the first frame and rendering the others with that model.
 */
class AnimationTest {
    static final String TURNTABLE = MainTest.PROJECT.resolve("scenes/turntable.java").toString();
    static final String GUMBO = MainTest.PROJECT.resolve("scenes/gumbo_teapot.sc").toString();
    static final String[] SMALL = {"-resolution", "64", "36", "-aa", "0", "1", "-bucket", "16", "hilbert", "-v", "0"};

    @TempDir
    static Path shared;
    static CliRun animation;

    @BeforeAll
    static void renderThreeFrames() {
        animation = MainTest.run(concat(new String[] {"render", TURNTABLE, "-anim", "1", "3", "-o",
            shared.resolve("turn.#.png").toString()}, SMALL));
        assertEquals(0, animation.code(), animation.err());
    }

    @TempDir
    Path folder;

    @Test
    void writesOneImagePerFrameWithSunflowsNames() throws IOException {
        for (int frame = 1; frame <= 3; frame++) {
            assertTrue(Files.isRegularFile(shared.resolve(String.format("turn.%04d.png", frame))), "frame " + frame);
            assertEquals(new RenderResult.Frame(frame, 1, 3), animation.results().get(frame - 1).frame(), animation.out());
        }
        try (var files = Files.list(shared)) {
            assertEquals(3, files.filter(f -> f.getFileName().toString().startsWith("turn.")).count());
        }
        assertFalse(animation.err().contains("every frame is the same"), animation.err());
        // The camera moves: frames differ.
        assertFalse(Arrays.equals(LassRenderTest.pixels(shared.resolve("turn.0001.png")),
            LassRenderTest.pixels(shared.resolve("turn.0002.png"))));
    }

    @Test
    void aFrameOfTheAnimationEqualsThatFrameRenderedAlone() throws IOException {
        CliRun alone = MainTest.run(concat(new String[] {"render", TURNTABLE, "-anim", "3", "3",
            "-o", folder.resolve("alone.#.png").toString()}, SMALL));
        assertEquals(0, alone.code(), alone.err());
        assertArrayEquals(LassRenderTest.pixels(shared.resolve("turn.0003.png")),
            LassRenderTest.pixels(folder.resolve("alone.0003.png")));
    }

    @Test
    void frameOneIsTheViewOfTheSceneTheTurntableOrbits() throws IOException {
        Path still = folder.resolve("gumbo.png");
        CliRun r = MainTest.run(concat(new String[] {"render", GUMBO, "-o", still.toString()},
            SMALL));
        assertEquals(0, r.code(), r.err());
        assertArrayEquals(LassRenderTest.pixels(still), LassRenderTest.pixels(shared.resolve("turn.0001.png")));
    }

    @Test
    void aSceneWithoutFramesRendersEqualFramesWithAWarning() throws IOException {
        CliRun r = MainTest.run(concat(new String[] {"render", GUMBO, "-anim", "4", "5", "-o",
            folder.resolve("still.#.png").toString()}, SMALL));
        assertEquals(0, r.code(), r.err());
        assertTrue(r.err().contains("does not read currentFrame(): every frame is the same image"), r.err());
        assertArrayEquals(LassRenderTest.pixels(folder.resolve("still.0004.png")),
            LassRenderTest.pixels(folder.resolve("still.0005.png")));
    }

    @Test
    void learnTrainsOnTheFirstFrameAndRendersTheOthersWithItsModelAndCutoff() throws IOException {
        Path model = folder.resolve("frame1.model");
        String[] learn = {"--learn", "--learn-share", "0.25", "--save-model", model.toString()};
        CliRun r = MainTest.run(concat(concat(new String[] {"render", TURNTABLE,
            "-anim", "1", "2", "-o", folder.resolve("learn.#.png").toString()}, learn), SMALL2));
        assertEquals(0, r.code(), r.err());
        assertEquals(2, r.results().size(), r.out());
        assertNotNull(r.results().get(0).lass().learning().patches(), r.out());
        assertNotNull(r.results().get(0).lass().learning().match(), r.out());
        assertEquals("learned (model of frame 1), cutoff of frame 1", r.results().get(1).lass().policy());
        // No full-depth patch after the first frame (issue 32: a model is paid once).
        assertEquals(0, r.results().get(1).lass().learning().patches().count(), r.out());
        // Frame 2 is frame 1's saved model at the cutoff it saved.
        CliRun adaptive = MainTest.run(concat(new String[] {"render", TURNTABLE, "-anim", "2", "2",
            "--adaptive", model.toString(), "-o", folder.resolve("adaptive.#.png").toString()}, SMALL2));
        assertEquals(0, adaptive.code(), adaptive.err());
        assertArrayEquals(LassRenderTest.pixels(folder.resolve("adaptive.0002.png")),
            LassRenderTest.pixels(folder.resolve("learn.0002.png")));
    }

    /** Two levels below the pixel, so the learned policy has decisions to make. */
    static final String[] SMALL2 = {"-resolution", "64", "36", "-aa", "0", "2", "-bucket", "16", "hilbert", "-v", "0"};

    @Test
    void badRangesAndPatternsAreUsageErrorsBeforeAnyFrame() {
        Path out = folder.resolve("x.png");
        CliRun noMark = MainTest.run(new String[] {"render", TURNTABLE, "-anim", "1", "2", "-o", out.toString()});
        assertEquals(2, noMark.code());
        assertTrue(noMark.err().contains("put a # for the frame number"), noMark.err());
        CliRun backwards = MainTest.run(new String[] {"render", TURNTABLE, "-anim", "3", "1"});
        assertEquals(2, backwards.code());
        assertTrue(backwards.err().contains("first frame comes after the last"), backwards.err());
        CliRun unwritable = MainTest.run(concat(new String[] {"render", TURNTABLE, "-anim", "1",
            "2", "-o", folder.resolve("missing/f.#.png").toString()}, SMALL));
        assertEquals(1, unwritable.code(), unwritable.err());
        assertTrue(unwritable.out().isEmpty(), "no frame rendered: " + unwritable.out());
    }
}
