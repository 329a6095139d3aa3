package org.lass.fuzz;


import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Random;
import java.util.zip.GZIPInputStream;
import java.util.zip.GZIPOutputStream;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.EdgeCasesMode;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.ShrinkingMode;
import net.jqwik.api.lifecycle.AddLifecycleHook;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;
import org.lass.model.ModelFile;
import org.lass.features.FeatureSet;
import org.lass.model.ModelTarget;
import org.lass.render.Checks;
import org.lass.render.Outputs;
import org.lass.render.PolicyChoice;
import org.lass.render.TrainingSettings;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.training.ArffSample;
import org.lass.training.RenderDefaults;
import org.lass.training.Trainer;
import org.lass.training.TrainerOptions;

/**
 * Mutations of lass ARFFs (a class and a score ARFF written by a tiny training render, plain and
 * gzipped), each given to {@code lass train}: a written model must load; a failure is one line.
 */
@AddLifecycleHook(Fuzz.Tries.class)
class ArffFuzzTest {
    enum Op { TRUNCATE, RANDOM_BYTES, DELETE_LINES, DUPLICATE_LINE, SWAP_LINES, REPLACE_NUMBERS, REPLACE_NUMBERS_AGAIN }

    /** The training ARFFs: name, whether the target is the score. */
    static final List<String> SOURCES = List.of("class.arff", "class.arff.gz", "score.arff", "score.arff.gz");

    static Path world;
    static Path inputs;
    static Path out;

    @BeforeContainer
    static void writeArffs() throws IOException {
        world = Files.createTempDirectory("lass-arff-fuzz");
        inputs = Files.createDirectory(world.resolve("in"));
        out = Files.createDirectory(world.resolve("out"));
        Path scratch = Files.createDirectory(world.resolve("scratch"));
        for (String target : List.of("class", "score")) {
            for (String name : List.of(target + ".arff", target + ".arff.gz")) {
                // render scenes/edges.sc -resolution 12 9 -aa 0 2 -threads 1 -v 0 --train m.model --features extended
                // --folds 2 --arff NAME, and for the score ARFFs --target score --classifier reptree
                boolean score = target.equals("score");
                TrainingSettings training = new TrainingSettings(score ? "reptree" : null, 2, RenderDefaults.SEED,
                    RenderDefaults.BALANCE, null, false, score ? ModelTarget.SCORE : null, FeatureSet.EXTENDED);
                JobRun.of(Jobs.of("edges.sc").withImage(Jobs.image(12, 9, 0, 2).withThreads(1))
                    .withPolicy(new PolicyChoice.Train(scratch.resolve("m.model"), null)).withTraining(training)
                    .withOutputs(new Outputs(null, null, null, null, inputs.resolve(name), null))).result();
            }
        }
        Fuzz.clear(scratch);
        Files.delete(scratch);
    }

    @AfterContainer
    static void removeWorld() throws IOException {
        Fuzz.writeTally("arff");
        Fuzz.clear(world);
        Files.delete(world);
    }

    record Case(int source, Op op, long seed, boolean textOfGzip) {
        @Override
        public String toString() {
            return "arff " + SOURCES.get(source) + " " + op + " seed " + seed + (textOfGzip ? " (text inside the gzip)" : "");
        }
    }

    @Provide
    Arbitrary<Case> cases() {
        return Combinators.combine(Arbitraries.integers().between(0, SOURCES.size() - 1), Arbitraries.of(Op.class),
            Arbitraries.longs(), Arbitraries.of(false, true)).as(Case::new);
    }

    @Property(tries = 200, seed = "15", shrinking = ShrinkingMode.OFF, edgeCases = EdgeCasesMode.NONE)
    void mutatedArffsTrainOrFailInOneLine(@ForAll("cases") Case c) throws IOException {
        Random random = new Random(c.seed());
        String name = SOURCES.get(c.source());
        boolean gz = name.endsWith(".gz");
        byte[] stored = Files.readAllBytes(inputs.resolve(name));
        StringBuilder what = new StringBuilder();
        byte[] mutated;
        if (gz && (c.textOfGzip() || !(c.op() == Op.TRUNCATE || c.op() == Op.RANDOM_BYTES))) {
            mutated = gzip(mutateText(gunzip(stored), c.op(), random, what));
        } else {
            mutated = gz ? mutateBytes(stored, c.op(), random, what) : mutateText(stored, c.op(), random, what);
        }
        Path mutant = inputs.resolve("fuzz_" + name);
        Files.write(mutant, mutated);
        String description = c + ": " + what;
        try {
            Fuzz.Outcome r = Fuzz.run(description, (stdout, stderr) -> train(mutant, name.startsWith("score")));
            Fuzz.tally("arff", r);
            Fuzz.check(description, r, out, inputs, mutant, file -> ModelFile.load(file), "m.model");
        } finally {
            Files.deleteIfExists(mutant);
            Fuzz.clear(out);
        }
    }

    /**
     * What {@code lass train ARFF -o m.model --folds 2} (with {@code --classifier reptree} for a score
     * ARFF) does, typed: the target read from the ARFF's header, the trainer's options checked against
     * it, one model trained without cross-validation.
     */
    private static void train(Path arff, boolean score) throws IOException {
        ModelTarget target = ArffSample.targetOf(arff);
        TrainerOptions options = Checks.trainerOptions(score ? "reptree" : RenderDefaults.TRAIN_CLASSIFIER, 2,
            RenderDefaults.SEED, RenderDefaults.TRAIN_MAX_INSTANCES, RenderDefaults.BALANCE, false, RenderDefaults.CUTOFF,
            target);
        options.crossValidate = false;
        Trainer.trainFromArffs(List.of(arff), out.resolve("m.model"), options, null);
    }

    private static byte[] mutateBytes(byte[] bytes, Op op, Random random, StringBuilder what) {
        return op == Op.TRUNCATE ? Fuzz.truncate(bytes, random, what) : Fuzz.randomBytes(bytes, random, what);
    }

    private static byte[] mutateText(byte[] bytes, Op op, Random random, StringBuilder what) {
        String text = new String(bytes, StandardCharsets.UTF_8);
        return switch (op) {
            case TRUNCATE -> Fuzz.truncate(bytes, random, what);
            case RANDOM_BYTES -> Fuzz.randomBytes(bytes, random, what);
            case DELETE_LINES -> Fuzz.deleteLines(text, random, what).getBytes(StandardCharsets.UTF_8);
            case DUPLICATE_LINE -> Fuzz.duplicateLine(text, random, what).getBytes(StandardCharsets.UTF_8);
            case SWAP_LINES -> Fuzz.swapLines(text, random, what).getBytes(StandardCharsets.UTF_8);
            case REPLACE_NUMBERS, REPLACE_NUMBERS_AGAIN -> Fuzz.replaceNumbers(text, random, what)
                .getBytes(StandardCharsets.UTF_8);
        };
    }

    static byte[] gunzip(byte[] bytes) throws IOException {
        try (InputStream in = new GZIPInputStream(new ByteArrayInputStream(bytes))) {
            return in.readAllBytes();
        }
    }

    static byte[] gzip(byte[] bytes) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try (GZIPOutputStream gz = new GZIPOutputStream(out)) {
            gz.write(bytes);
        }
        return out.toByteArray();
    }
}
