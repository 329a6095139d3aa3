package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;
import java.io.PrintStream;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.lass.sampling.Policies;
import org.lass.testkit.ProjectDir;

/**
 * The typed render API: bad values of a {@link RenderJob} fail with the command line's messages, and
 * what Spark ships of a job survives Java serialization. That a job renders what the flags meaning
 * the same render: {@code cli.MainTest}.
 */
class RenderJobTest {
    static final Path EDGES = ProjectDir.resolve("scenes/edges.sc");
    static final Path MODEL = ProjectDir.resolve("models/edges-j48-t0.1.model");
    static final ImageSettings SMALL_IMAGE = ImageSettings.SCENE.withResolution(96, 64).withAntiAliasing(0, 2)
        .withFilter("gaussian").withThreads(2).withVerbosity(0);
    static final PrintStream NOWHERE = new PrintStream(PrintStream.nullOutputStream());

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
