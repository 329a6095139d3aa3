package org.lass.fuzz;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.stream.Stream;
import java.util.zip.ZipEntry;
import java.util.zip.ZipFile;
import java.util.zip.ZipOutputStream;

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
import org.lass.render.Backend;
import org.lass.render.PolicyChoice;
import org.lass.testkit.Jobs;

/**
 * Mutations of every shipped model ({@code models/} and the stored test model), as whole files and
 * entry by entry (the JSON metadata and ARFF header as text, the serialized classifier as bytes),
 * each used for a tiny {@code render --adaptive} through the command line.
 */
@AddLifecycleHook(Fuzz.Tries.class)
class ModelFuzzTest {
    enum Op {
        TRUNCATE_FILE, RANDOM_BYTES_FILE, INFO_TEXT, HEADER_TEXT, SERIALIZED_TRUNCATE, SERIALIZED_BYTES,
        DROP_ENTRY, SWAP_ENTRIES
    }

    static Path world;
    static Path out;
    static final List<Path> MODELS = new ArrayList<>();

    @BeforeContainer
    static void listModels() throws IOException {
        world = Files.createTempDirectory("lass-model-fuzz");
        out = Files.createDirectory(world.resolve("out"));
        try (Stream<Path> files = Files.list(Fuzz.PROJECT.resolve("models"))) {
            files.filter(p -> p.toString().endsWith(".model")).sorted().forEach(MODELS::add);
        }
        MODELS.add(Fuzz.PROJECT.resolve("src/test/resources/models/synthetic-paper-j48.lassmodel"));
    }

    @AfterContainer
    static void removeWorld() throws IOException {
        Fuzz.writeTally("models");
        Fuzz.clear(world);
        Files.delete(world);
    }

    record Case(int model, Op op, long seed, boolean weka) {
        @Override
        public String toString() {
            return "model " + MODELS.get(model).getFileName() + " " + op + " seed " + seed + (weka ? " weka" : " compiled");
        }
    }

    @Provide
    Arbitrary<Case> cases() {
        return Combinators.combine(Arbitraries.integers().between(0, MODELS.size() - 1), Arbitraries.of(Op.class),
            Arbitraries.longs(), Arbitraries.of(false, true)).as(Case::new);
    }

    @Property(tries = 200, seed = "15", shrinking = ShrinkingMode.OFF, edgeCases = EdgeCasesMode.NONE)
    void mutatedModelsRenderOrFailInOneLine(@ForAll("cases") Case c) throws IOException {
        Random random = new Random(c.seed());
        byte[] bytes = Files.readAllBytes(MODELS.get(c.model()));
        StringBuilder what = new StringBuilder();
        byte[] mutated = switch (c.op()) {
            case TRUNCATE_FILE -> Fuzz.truncate(bytes, random, what);
            case RANDOM_BYTES_FILE -> Fuzz.randomBytes(bytes, random, what);
            default -> mutateEntries(bytes, c.op(), random, what);
        };
        Path mutant = world.resolve("fuzz.model");
        Files.write(mutant, mutated);
        String description = c + ": " + what;
        try {
            // render scenes/edges.sc -resolution 8 6 -aa 0 2 -threads 1 -v 0 --adaptive MUTANT --backend weka|auto -o x.png
            Fuzz.Outcome r = Fuzz.render(description, Jobs.of("edges.sc").withImage(Jobs.image(8, 6, 0, 2).withThreads(1))
                .withPolicy(new PolicyChoice.Learned(mutant, null, c.weka() ? Backend.WEKA : Backend.AUTO))
                .withOutputs(Jobs.writing(out.resolve("x.png"))));
            Fuzz.tally("models", r);
            Fuzz.check(description, r, out, world, mutant, Fuzz.IMAGE, "x.png");
        } finally {
            Files.deleteIfExists(mutant);
            Fuzz.clear(out);
        }
    }

    /** Unpacks the zip, changes one entry (or drops or swaps entries), packs it again. */
    private static byte[] mutateEntries(byte[] model, Op op, Random random, StringBuilder what) throws IOException {
        Path temp = Files.createTempFile(world, "original", ".zip");
        Map<String, byte[]> entries = new LinkedHashMap<>();
        try {
            Files.write(temp, model);
            try (ZipFile zip = new ZipFile(temp.toFile())) {
                for (ZipEntry e : java.util.Collections.list(zip.entries())) {
                    try (InputStream in = zip.getInputStream(e)) {
                        entries.put(e.getName(), in.readAllBytes());
                    }
                }
            }
        } finally {
            Files.delete(temp);
        }
        List<String> names = new ArrayList<>(entries.keySet());
        switch (op) {
            case INFO_TEXT, HEADER_TEXT -> {
                String name = op == Op.INFO_TEXT ? "info.json" : "header.arff";
                String text = new String(entries.get(name), StandardCharsets.UTF_8);
                what.append(name).append(": ");
                String changed = switch (random.nextInt(4)) {
                    case 0 -> Fuzz.deleteLines(text, random, what);
                    case 1 -> Fuzz.duplicateLine(text, random, what);
                    case 2 -> Fuzz.swapLines(text, random, what);
                    default -> Fuzz.replaceNumbers(text, random, what);
                };
                entries.put(name, changed.getBytes(StandardCharsets.UTF_8));
            }
            case SERIALIZED_TRUNCATE -> {
                what.append("model.ser: ");
                entries.put("model.ser", Fuzz.truncate(entries.get("model.ser"), random, what));
            }
            case SERIALIZED_BYTES -> {
                what.append("model.ser: ");
                entries.put("model.ser", Fuzz.randomBytes(entries.get("model.ser"), random, what));
            }
            case DROP_ENTRY -> {
                String name = names.get(random.nextInt(names.size()));
                what.append("dropped ").append(name);
                entries.remove(name);
            }
            case SWAP_ENTRIES -> {
                String a = names.get(random.nextInt(names.size()));
                String b = names.get(random.nextInt(names.size()));
                what.append("swapped contents of ").append(a).append(" and ").append(b);
                byte[] t = entries.get(a);
                entries.put(a, entries.get(b));
                entries.put(b, t);
            }
            default -> throw new IllegalArgumentException(op.toString());
        }
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (ZipOutputStream zip = new ZipOutputStream(bytes)) {
            for (Map.Entry<String, byte[]> e : entries.entrySet()) {
                zip.putNextEntry(new ZipEntry(e.getKey()));
                zip.write(e.getValue());
                zip.closeEntry();
            }
        }
        return bytes.toByteArray();
    }
}
