package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.lass.cli.Main;
import org.lass.sampling.Policies;
import org.lass.testkit.ProjectDir;

/**
 * The typed render API: a {@link RenderJob} built in code renders what the command line renders
 * with the flags that mean the same (image bytes, samples, policy), bad values fail with the
 * command line's messages, and what Spark ships of a job survives Java serialization.
 */
class RenderJobTest {
    static final Path EDGES = ProjectDir.resolve("scenes/edges.sc");
    static final Path MODEL = ProjectDir.resolve("models/edges-j48-t0.1.model");
    static final String[] SMALL = {"-resolution", "96", "64", "-aa", "0", "2", "-filter", "gaussian", "-threads", "2",
        "-v", "0"};
    static final ImageSettings SMALL_IMAGE = ImageSettings.SCENE.withResolution(96, 64).withAntiAliasing(0, 2)
        .withFilter("gaussian").withThreads(2).withVerbosity(0);
    static final PrintStream NOWHERE = new PrintStream(PrintStream.nullOutputStream());

    @TempDir
    Path folder;

    static Stream<Arguments> jobs() {
        return Stream.of(
            Arguments.of(new PolicyChoice.Stock(), new String[] {}),
            Arguments.of(new PolicyChoice.BuiltIn(Policies.CONTRAST), new String[] {"--policy", "contrast"}),
            Arguments.of(new PolicyChoice.Learned(MODEL, 0.3, null), new String[] {"--adaptive", MODEL.toString(),
                "--cutoff", "0.3"}),
            Arguments.of(new PolicyChoice.Learn(null, 0.2, null), new String[] {"--learn", "--learn-share", "0.2"}));
    }

    @ParameterizedTest
    @MethodSource("jobs")
    void aJobRendersWhatItsFlagsRender(PolicyChoice policy, String[] flags) throws Exception {
        Path typed = folder.resolve("typed.png");
        Path cli = folder.resolve("cli.png");
        List<RenderResult> fromJob = RenderJob.of(EDGES).withImage(SMALL_IMAGE).withPolicy(policy)
            .withOutputs(Outputs.NONE.withImage(typed)).run(NOWHERE, NOWHERE);
        List<String> args = new ArrayList<>(List.of(EDGES.toString()));
        args.addAll(List.of(SMALL));
        args.addAll(List.of(flags));
        args.addAll(List.of("-o", cli.toString()));
        Main.Rendered fromFlags = Main.render(args.toArray(String[]::new), NOWHERE, NOWHERE);
        assertEquals(0, fromFlags.code());
        assertEquals(1, fromJob.size());
        assertArrayEquals(Files.readAllBytes(cli), Files.readAllBytes(typed));
        RenderResult a = fromJob.get(0);
        RenderResult b = fromFlags.results().get(0);
        assertEquals(b.samples(), a.samples());
        assertEquals(b.sampler(), a.sampler());
        assertEquals(b.lass() == null ? null : b.lass().policy(), a.lass() == null ? null : a.lass().policy());
    }

    @Test
    void badValuesFailWithTheCommandLinesMessages() {
        RenderJob job = RenderJob.of(EDGES).withImage(SMALL_IMAGE).withPolicy(new PolicyChoice.BuiltIn(Policies.ORACLE));
        UsageException threshold = assertThrows(UsageException.class,
            () -> job.withLabels(LabelSettings.DEFAULT.withThreshold(-1.0)).run(NOWHERE, NOWHERE));
        assertEquals("--threshold must be a finite number >= 0, got -1.0", threshold.getMessage());
        UsageException share = assertThrows(UsageException.class, () -> job.withPolicy(new PolicyChoice.Learn(null, 1.5,
            null)).run(NOWHERE, NOWHERE));
        assertEquals("--learn-share must be in (0, 1), got 1.5", share.getMessage());
        UsageException pathGi = assertThrows(UsageException.class, () -> new ImageSettings(null, null, null, null, null,
            null, null, null, null, null, null, null, false, true, false, 4, null, 0, 2, false, false));
        assertEquals("-nogi and -pathgi contradict each other", pathGi.getMessage());
    }

    @Test
    void whatSparkShipsOfAJobSurvivesSerialization() throws Exception {
        RenderJob job = RenderJob.of(EDGES).withImage(SMALL_IMAGE).withPolicy(new PolicyChoice.Learned(MODEL, 0.4,
            Backend.WEKA)).withLabels(new LabelSettings(null, 0.1, 2.0));
        BucketRender.TaskJob shipped = BucketRender.of(job).taskJob();
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (ObjectOutputStream out = new ObjectOutputStream(bytes)) {
            out.writeObject(shipped);
        }
        try (ObjectInputStream in = new ObjectInputStream(new ByteArrayInputStream(bytes.toByteArray()))) {
            assertEquals(shipped, in.readObject());
        }
        assertEquals(new PolicyChoice.Learned(null, 0.4, Backend.WEKA), shipped.policy());
    }
}
