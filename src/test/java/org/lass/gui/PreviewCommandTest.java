package org.lass.gui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import picocli.CommandLine;
import org.lass.testkit.CliRun;

/** {@code lass preview} flags: checked before any window opens, one-line errors, exit codes. */
class PreviewCommandTest {
    @TempDir
    Path folder;

    private static CliRun lass(String... args) {
        return CliRun.of(args);
    }

    private static PreviewCommand parsed(String... args) {
        PreviewCommand command = new PreviewCommand();
        new CommandLine(command).parseArgs(args);
        return command;
    }

    @Test
    void flagsBecomeARequest() throws Exception {
        Path scene = GuiTestScenes.spheres(folder, 32, 24, 0, 1);
        PreviewCommand.PreparedPreview prepared = parsed(scene.toString(), "--policy", "oracle", "--threshold", "0.02",
                "-aa", "0", "2", "-resolution", "40", "30", "-threads", "1").prepare();
        PreviewRequest request = prepared.request();
        assertEquals(scene, request.scene());
        assertEquals("oracle", request.policy().policyName());
        assertEquals(0.02, request.policy().threshold());
        assertEquals(org.lass.features.LabelKind.MEAN, request.policy().label());
        assertEquals(org.lass.features.LabelKind.MSE, parsed(scene.toString(), "--policy", "oracle", "--label", "mse")
                .prepare().request().policy().label());
        assertArrayEquals(new int[] {0, 2}, request.antiAliasing());
        assertArrayEquals(new int[] {40, 30}, request.resolution());
        assertEquals(1, request.threads());
        assertNull(prepared.reference());

        PreviewCommand.PreparedPreview noScene = parsed().prepare();
        assertNull(noScene.request(), "without a scene nothing renders until one is opened");
        assertEquals("contrast", noScene.template().policy().policyName());

        PreviewCommand.PreparedPreview training = parsed(scene.toString(), "--train", "m.model").prepare();
        assertEquals("full", training.request().policy().policyName());
        assertTrue(training.request().policy().note().contains("--train m.model"));

        PolicyChoice learn = parsed(scene.toString(), "--learn").prepare().request().policy();
        assertTrue(learn.isLearn());
        assertEquals(LearnPreview.THRESHOLD, learn.threshold(), "render --learn's label threshold");
        assertTrue(parsed(scene.toString(), "--policy", "ipr").prepare().request().policy().isIpr());
        assertTrue(parsed(scene.toString(), "--policy", "learn").prepare().request().policy().isLearn(),
                "the preview's spelling of --learn");
        PreviewRequest repeated = parsed(scene.toString(), "-resolution", "20", "10", "-resolution", "40", "30", "-aa",
                "0", "0", "-aa", "1", "2").prepare().request();
        assertArrayEquals(new int[] {40, 30}, repeated.resolution(), "the last -resolution wins, as in render");
        assertArrayEquals(new int[] {1, 2}, repeated.antiAliasing());
        assertEquals(org.lass.training.RenderDefaults.THRESHOLD, parsed(scene.toString(), "--policy", "oracle").prepare()
                .request().policy().threshold(), "render's default threshold");
    }

    @Test
    void badFlagsAreUsageErrors() throws Exception {
        Path scene = GuiTestScenes.spheres(folder, 32, 24, 0, 1);
        String[][] cases = {
            {"--policy", "sharpest"},
            {"--policy", "full", "--adaptive", "m.model"},
            {"--train", "m.model", "--adaptive", "m.model"},
            {"--learn", "--policy", "full"},
            {"--cutoff", "1.5"},
            {"--threshold", "-0.1"},
            {"--label", "median"},
            {"-aa", "2", "0"},
            {"-resolution", "0", "10"},
            {"-resolution", "20000", "10"},
            {"-aa", "6", "6"},
            {"-threads", "-1"},
            {"-v", "9"},
            {"--cutoff", "-1"},
            {folder.resolve("missing.sc").toString()},
        };
        for (String[] flags : cases) {
            String[] args = new String[flags.length + 2];
            args[0] = "preview";
            args[1] = flags[0].startsWith("-") ? scene.toString() : "--threshold=0.1";
            System.arraycopy(flags, 0, args, 2, flags.length);
            CliRun run = lass(args);
            assertEquals(2, run.code(), String.join(" ", args) + " -> " + run.err());
            assertTrue(run.err().startsWith("lass: error: "), run.err());
            assertEquals(1, run.err().strip().lines().count(), run.err());
        }
        assertTrue(lass("preview", "--policy", "sharpest").err().contains("unknown policy 'sharpest'"));
        assertTrue(lass("preview", scene.toString(), "-resolution", "20000", "10").err()
                .contains("image width must be 1..16384 pixels, got 20000"), "render's resolution limit");
        assertThrows(CommandLine.ParameterException.class, () -> parsed("--policy", "sharpest"),
                "--policy is converted as render converts it, while parsing");
    }

    @Test
    void unreadableInputsFailInOneLine() {
        CliRun reference = lass("preview", "--reference", folder.resolve("ref.png").toString());
        assertEquals(1, reference.code(), reference.err());
        assertTrue(reference.err().contains("ref.png"), reference.err());
        CliRun model = lass("preview", "--adaptive", folder.resolve("m.model").toString());
        assertEquals(1, model.code(), model.err());
        assertTrue(model.err().contains("m.model"), model.err());
        assertEquals(1, model.err().strip().lines().count(), model.err());
        assertThrows(java.io.IOException.class,
                () -> parsed("--reference", folder.resolve("ref.png").toString()).prepare());
    }

    @Test
    void withoutADisplayThePreviewSaysSo() throws Exception {
        Assumptions.assumeTrue(System.getenv("DISPLAY") == null, "a DISPLAY is set: this would open a window");
        Path scene = GuiTestScenes.spheres(folder, 32, 24, 0, 1);
        CliRun run = lass("preview", scene.toString());
        assertEquals(1, run.code(), run.err());
        assertTrue(run.err().contains("needs a display"), run.err());
    }

    @Test
    void helpListsTheFlags() {
        CliRun run = lass("preview", "--help");
        assertEquals(0, run.code());
        for (String flag : new String[] {"--adaptive", "--train", "--policy", "-aa", "-resolution", "--reference",
            "--threshold", "--cutoff"}) {
            assertTrue(run.out().contains(flag), flag + " missing from:\n" + run.out());
        }
    }
}
