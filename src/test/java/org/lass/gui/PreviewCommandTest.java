package org.lass.gui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.lass.features.LabelKind;
import org.lass.sampling.Policies;
import org.lass.testkit.ProjectDir;
import org.lass.training.RenderDefaults;

import picocli.CommandLine;
import org.lass.cli.CliRun;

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
        assertEquals(new org.lass.render.PolicyChoice.BuiltIn(Policies.ORACLE), request.policy().policy());
        assertEquals(0.02, request.labels().threshold());
        assertEquals(LabelKind.MEAN, request.job().labelRule().kind(), "render's default label");
        assertEquals(LabelKind.MSE, parsed(scene.toString(), "--policy", "oracle", "--label", "mse")
                .prepare().request().labels().label());
        assertEquals(0, request.image().aaMin());
        assertEquals(2, request.image().aaMax());
        assertEquals(40, request.image().width());
        assertEquals(30, request.image().height());
        assertEquals(1, request.image().threads());
        assertNull(prepared.reference());

        PreviewCommand.PreparedPreview noScene = parsed().prepare();
        assertNull(noScene.request(), "without a scene nothing renders until one is opened");
        assertTrue(noScene.template().policy().is(Policies.CONTRAST));

        PreviewCommand.PreparedPreview training = parsed(scene.toString(), "--train", "m.model").prepare();
        assertEquals(new org.lass.render.PolicyChoice.BuiltIn(Policies.FULL), training.request().policy().policy());
        assertTrue(training.request().policy().note().contains("--train m.model"));

        PreviewRequest learn = parsed(scene.toString(), "--learn").prepare().request();
        assertTrue(learn.policy().isLearn());
        assertEquals(RenderDefaults.LEARN_THRESHOLD, learn.job().labelRule().threshold(), "render --learn's label threshold");
        assertTrue(parsed(scene.toString(), "--policy", "ipr").prepare().request().policy().isIpr());
        assertEquals("ipr", parsed(scene.toString(), "--policy", "ipr").prepare().request().job().image().sampler(),
                "render -sampler ipr");
        assertTrue(parsed(scene.toString(), "--policy", "learn").prepare().request().policy().isLearn(),
                "the preview's spelling of --learn");
        PreviewRequest repeated = parsed(scene.toString(), "-resolution", "20", "10", "-resolution", "40", "30", "-aa",
                "0", "0", "-aa", "1", "2").prepare().request();
        assertEquals(40, repeated.image().width(), "the last -resolution wins, as in render");
        assertEquals(1, repeated.image().aaMin());
        assertEquals(2, repeated.image().aaMax());
        assertEquals(RenderDefaults.THRESHOLD, parsed(scene.toString(), "--policy", "oracle").prepare()
                .request().job().labelRule().threshold(), "render's default threshold");
    }

    /** The job a preview renders is the one {@code lass render} builds from the same flags. */
    @ParameterizedTest
    @ValueSource(strings = {"--policy oracle --threshold 0.02 --label mse", "--learn", "--quality 40",
        "--learn --quality 35.5", "--learn --cutoff 0.3", "--adaptive MODEL", "--adaptive MODEL --cutoff 0.4",
        "--adaptive MODEL --quality 40"})
    void theFlagsMakeRendersJob(String flags) throws Exception {
        Path scene = GuiTestScenes.spheres(folder, 32, 24, 0, 2);
        String model = ProjectDir.resolve("models/spheres-j48-t0.1.model").toString();
        List<String> args = new ArrayList<>(List.of(scene.toString(), "-aa", "0", "2", "-resolution", "32", "24",
                "-threads", "1"));
        for (String flag : flags.split(" ")) {
            args.add(flag.equals("MODEL") ? model : flag);
        }
        org.lass.render.RenderJob preview = parsed(args.toArray(String[]::new)).prepare().request().job();
        org.lass.render.RenderJob render = org.lass.cli.Main.sparkJob(args);
        assertEquals(render.policy(), preview.policy(), flags);
        assertEquals(render.labels(), preview.labels(), flags);
        assertEquals(render.training(), preview.training(), flags);
        assertEquals(render.image().withSampler(null), preview.image().withSampler(null), flags);
    }

    @Test
    void qualityGetsRendersRulesAndMessages() throws Exception {
        Path scene = GuiTestScenes.spheres(folder, 32, 24, 0, 2);
        assertEquals(40.0, parsed(scene.toString(), "--quality", "40").prepare().request().policy().policy().quality());
        String[][] cases = {
            {"--quality", "0"},
            {"--quality", "100.5"},
            {"--quality", "NaN"},
            {"--quality", "40", "--policy", "full"},
            {"--quality", "40", "--policy", "ipr"},
            {"--quality", "40", "--train", "m.model"},
            {"--quality", "40", "--learn", "--cutoff", "0.3"},
            {"--quality", "forty"},
        };
        for (String[] flags : cases) {
            String[] args = new String[flags.length + 2];
            args[0] = "preview";
            args[1] = scene.toString();
            System.arraycopy(flags, 0, args, 2, flags.length);
            CliRun preview = lass(args);
            assertEquals(2, preview.code(), String.join(" ", args) + " -> " + preview.err());
            assertEquals(1, preview.err().strip().lines().count(), preview.err());
            args[0] = "render";
            CliRun render = lass(args);
            assertEquals(2, render.code(), String.join(" ", args) + " -> " + render.err());
            if (!flags[flags.length - 1].equals("ipr")) {
                assertEquals(withoutHelp(render.errorLine()), withoutHelp(preview.errorLine()), "render's message for "
                        + String.join(" ", flags));
            }
        }
    }

    /** An error line without picocli's pointer to the command's help. */
    private static String withoutHelp(String line) {
        return line.replaceFirst(" \\(see: lass \\w+ --help\\)$", "");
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
            "--threshold", "--cutoff", "--quality"}) {
            assertTrue(run.out().contains(flag), flag + " missing from:\n" + run.out());
        }
    }
}
