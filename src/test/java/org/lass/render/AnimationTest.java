package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;

/**
 * {@code render -anim START END} as a typed job ({@link RenderJob.Frames}): one image per frame under
 * Sunflow's names, each frame the image of that frame rendered alone, frame 1 of the turntable the
 * view of the scene it orbits, and {@code --learn} learning on the first frame and rendering the
 * others with that model.
 */
class AnimationTest {
    static final RenderJob TURNTABLE = Jobs.of("turntable.java");
    static final RenderJob GUMBO = Jobs.of("gumbo_teapot.sc");
    static final ImageSettings SMALL = Jobs.image(64, 36, 0, 1).withBucket(16, "hilbert");
    /** Two levels below the pixel, so the learned policy has decisions to make. */
    static final ImageSettings SMALL2 = Jobs.image(64, 36, 0, 2).withBucket(16, "hilbert");

    @TempDir
    static Path shared;
    static JobRun animation;

    @BeforeAll
    static void renderThreeFrames() {
        animation = JobRun.of(TURNTABLE.withImage(SMALL).withFrames(new RenderJob.Frames(1, 3))
            .withOutputs(Jobs.writing(shared.resolve("turn.#.png"))));
    }

    @TempDir
    Path folder;

    static int[] pixels(Path png) throws IOException {
        BufferedImage image = ImageIO.read(png.toFile());
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    @Test
    void writesOneImagePerFrameWithSunflowsNames() throws IOException {
        for (int frame = 1; frame <= 3; frame++) {
            assertTrue(Files.isRegularFile(shared.resolve(String.format("turn.%04d.png", frame))), "frame " + frame);
            assertEquals(new RenderResult.Frame(frame, 1, 3), animation.results().get(frame - 1).frame());
        }
        try (var files = Files.list(shared)) {
            assertEquals(3, files.filter(f -> f.getFileName().toString().startsWith("turn.")).count());
        }
        assertFalse(animation.err().contains("every frame is the same"), animation.err());
        // The camera moves: frames differ.
        assertFalse(Arrays.equals(pixels(shared.resolve("turn.0001.png")), pixels(shared.resolve("turn.0002.png"))));
    }

    @Test
    void aFrameOfTheAnimationEqualsThatFrameRenderedAlone() throws IOException {
        JobRun.of(TURNTABLE.withImage(SMALL).withFrames(new RenderJob.Frames(3, 3))
            .withOutputs(Jobs.writing(folder.resolve("alone.#.png")))).result();
        assertArrayEquals(pixels(shared.resolve("turn.0003.png")), pixels(folder.resolve("alone.0003.png")));
    }

    @Test
    void frameOneIsTheViewOfTheSceneTheTurntableOrbits() throws IOException {
        Path still = folder.resolve("gumbo.png");
        JobRun.of(GUMBO.withImage(SMALL).withOutputs(Jobs.writing(still))).result();
        assertArrayEquals(pixels(still), pixels(shared.resolve("turn.0001.png")));
    }

    @Test
    void aSceneWithoutFramesRendersEqualFramesWithAWarning() throws IOException {
        JobRun r = JobRun.of(GUMBO.withImage(SMALL).withFrames(new RenderJob.Frames(4, 5))
            .withOutputs(Jobs.writing(folder.resolve("still.#.png"))));
        assertTrue(r.err().contains("does not read currentFrame(): every frame is the same image"), r.err());
        assertArrayEquals(pixels(folder.resolve("still.0004.png")), pixels(folder.resolve("still.0005.png")));
    }

    @Test
    void learnTrainsOnTheFirstFrameAndRendersTheOthersWithItsModelAndCutoff() throws IOException {
        Path model = folder.resolve("frame1.model");
        JobRun r = JobRun.of(TURNTABLE.withImage(SMALL2).withFrames(new RenderJob.Frames(1, 2))
            .withPolicy(new PolicyChoice.Learn(null, 0.25, null))
            .withOutputs(new Outputs(folder.resolve("learn.#.png"), null, null, model, null)));
        assertEquals(2, r.results().size());
        assertNotNull(r.results().get(0).lass().learning().patches(), r.results().get(0).toString());
        assertNotNull(r.results().get(0).lass().learning().match(), r.results().get(0).toString());
        assertEquals("learned (model of frame 1), cutoff of frame 1", r.results().get(1).lass().policy());
        // No full-depth patch after the first frame (issue 32: a model is paid once).
        assertEquals(0, r.results().get(1).lass().learning().patches().count(), r.results().get(1).toString());
        // Frame 2 is frame 1's saved model at the cutoff it saved.
        JobRun.of(TURNTABLE.withImage(SMALL2).withFrames(new RenderJob.Frames(2, 2))
            .withPolicy(new PolicyChoice.Learned(model, null, null))
            .withOutputs(Jobs.writing(folder.resolve("adaptive.#.png")))).result();
        assertArrayEquals(pixels(folder.resolve("adaptive.0002.png")), pixels(folder.resolve("learn.0002.png")));
    }

    @Test
    void badRangesAndPatternsAreUsageErrorsBeforeAnyFrame() {
        Path out = folder.resolve("x.png");
        RenderJob frames = TURNTABLE.withImage(ImageSettings.SCENE);
        String noMark = JobRun.usageError(frames.withFrames(new RenderJob.Frames(1, 2)).withOutputs(Jobs.writing(out)));
        assertTrue(noMark.contains("put a # for the frame number"), noMark);
        String backwards = JobRun.usageError(frames.withFrames(new RenderJob.Frames(3, 1)));
        assertTrue(backwards.contains("first frame comes after the last"), backwards);
        // A folder that does not exist: a failure (not a usage error), before any frame is done.
        List<RenderResult> done = new ArrayList<>();
        PrintStream nowhere = new PrintStream(PrintStream.nullOutputStream());
        RuntimeException unwritable = assertThrows(RuntimeException.class, () -> TURNTABLE.withImage(SMALL)
            .withFrames(new RenderJob.Frames(1, 2)).withOutputs(Jobs.writing(folder.resolve("missing/f.#.png")))
            .render(new Io(nowhere, nowhere), null, r -> done.add(r.render()), false));
        assertFalse(unwritable instanceof UsageException, unwritable.toString());
        assertEquals(List.of(), done, "no frame rendered");
    }
}
