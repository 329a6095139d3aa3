package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.lass.testkit.Args.concat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.features.FeatureSet;
import org.lass.render.LabelSettings;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.render.TrainingSettings;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.training.RenderDefaults;

/**
 * lass's render flags on the command line: bad flags, models and paths give one error line and
 * their exit code, and leave no partial model. The model they use is trained as a typed job.
 */
class LassFlagsTest {
    static final String EDGES = MainTest.EDGES;

    @TempDir
    static Path shared;
    static Path model;

    @TempDir
    Path folder;

    /** The model the bad-model cases are made from: J48 on glass.sc, extended features, T = 0.02. */
    @BeforeAll
    static void trainModel() {
        model = shared.resolve("glass-j48.model");
        RenderJob glass = RenderJob.of(MainTest.PROJECT.resolve("scenes/glass.sc"))
            .withImage(Jobs.image(48, 36, 0, 2).withFilter("gaussian"));
        JobRun.of(glass.withPolicy(new PolicyChoice.Train(model, null)).withLabels(LabelSettings.DEFAULT.withThreshold(0.02))
            .withTraining(new TrainingSettings(null, 3, RenderDefaults.SEED, RenderDefaults.BALANCE, null, false, null,
                FeatureSet.EXTENDED)));
    }

    @Test
    void badLassFlagsGiveOneLineAndExitCode() throws IOException {
        Path corrupt = folder.resolve("corrupt.model");
        Files.write(corrupt, new byte[] {1, 2, 3, 4, 5});
        Path truncated = folder.resolve("truncated.model");
        byte[] bytes = Files.readAllBytes(model);
        Files.write(truncated, java.util.Arrays.copyOf(bytes, bytes.length / 2));
        String[][] usage = {
            {"render", EDGES, "--policy", "magic"},
            {"render", EDGES, "--train", folder.resolve("m.model").toString(), "-aa", "0", "0"},
            {"render", EDGES, "--train", folder.resolve("no/such/dir/m.model").toString()},
            {"render", EDGES, "--train", folder.resolve("m.model").toString(), "--classifier", "weka.classifiers.Nope"},
            {"render", EDGES, "--train", folder.resolve("m.model").toString(), "--classifier", "j48 -Q banana"},
            {"render", EDGES, "--adaptive", model.toString(), "--cutoff", "1.5"},
            {"render", EDGES, "--adaptive", model.toString(), "--train", folder.resolve("m.model").toString()},
            {"render", EDGES, "--policy", "full", "-sampler", "bucket"},
            {"render", EDGES, "--heatmap", folder.resolve("h.jpg").toString()},
        };
        for (String[] args : usage) {
            CliRun r = MainTest.run(concat(args, "-resolution", "32", "24", "-v", "0"));
            assertEquals(2, r.code(), String.join(" ", args) + "\n" + r.err());
            assertOneErrorLine(r, args);
        }
        Path noClass = folder.resolve("noclass.model");
        withoutClassAttribute(model, noClass);
        String[][] failures = {
            {"render", EDGES, "--adaptive", noClass.toString()},
            {"render", EDGES, "--adaptive", folder.resolve("missing.model").toString()},
            {"render", EDGES, "--adaptive", corrupt.toString()},
            {"render", EDGES, "--adaptive", truncated.toString()},
            {"render", EDGES, "--adaptive", model.toString(), "-aa", "0", "3"},
            {"render", EDGES, "--adaptive", model.toString(), "--features", "paper"},
        };
        for (String[] args : failures) {
            CliRun r = MainTest.run(concat(args, "-resolution", "32", "24", "-v", "0"));
            assertTrue(r.code() != 0, String.join(" ", args));
            assertOneErrorLine(r, args);
        }
        try (Stream<Path> files = Files.list(folder)) {
            assertFalse(files.anyMatch(p -> p.getFileName().toString().startsWith("m.model")), "no partial model");
        }
    }

    /** A copy of a model file whose stored header lacks the class attribute. */
    static void withoutClassAttribute(Path model, Path target) throws IOException {
        try (java.util.zip.ZipInputStream in = new java.util.zip.ZipInputStream(Files.newInputStream(model));
             java.util.zip.ZipOutputStream out = new java.util.zip.ZipOutputStream(Files.newOutputStream(target))) {
            for (java.util.zip.ZipEntry e; (e = in.getNextEntry()) != null; ) {
                byte[] bytes = in.readAllBytes();
                if (e.getName().equals("header.arff")) {
                    String text = new String(bytes, java.nio.charset.StandardCharsets.UTF_8);
                    bytes = text.replaceAll("(?m)^@attribute refine .*$", "")
                        .getBytes(java.nio.charset.StandardCharsets.UTF_8);
                    assertFalse(text.equals(new String(bytes, java.nio.charset.StandardCharsets.UTF_8)),
                        "header.arff has no class attribute line to remove");
                }
                out.putNextEntry(new java.util.zip.ZipEntry(e.getName()));
                out.write(bytes);
                out.closeEntry();
            }
        }
    }

    private static void assertOneErrorLine(CliRun r, String[] args) {
        List<String> lines = r.err().lines().filter(l -> !l.isBlank()).toList();
        assertEquals(1, lines.size(), String.join(" ", args) + "\n" + r.err());
        assertTrue(lines.get(0).startsWith("lass: error: "), lines.get(0));
        assertFalse(r.err().contains("\tat "), "stack trace for " + String.join(" ", args));
    }

}
