package org.lass.fuzz;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import java.util.zip.CRC32;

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
import org.lass.render.ImageSettings;
import org.lass.testkit.Jobs;

/**
 * Mutations of the stored reference images ({@code src/test/resources/reference/}) as bytes and as
 * PNG chunks (deleted, duplicated, swapped; header numbers replaced by huge, zero or negative ones
 * with a valid checksum), each given to a tiny {@code render --reference} of its scene at its size.
 */
@AddLifecycleHook(Fuzz.Tries.class)
class ReferenceFuzzTest {
    enum Op { TRUNCATE, RANDOM_BYTES, DELETE_CHUNK, DUPLICATE_CHUNK, SWAP_CHUNKS, HEADER_NUMBERS }

    private static final Pattern NAME = Pattern.compile("([a-z_]+)-(\\d+)x(\\d+)-.*\\.png");
    static final int[] ODD_INTS = {0, 1, -1, 0x7fffffff, 0x80000000, 65535, 1 << 20, 3, 7, 16, 99};

    static Path world;
    static Path out;
    static final List<Path> IMAGES = new ArrayList<>();

    @BeforeContainer
    static void listImages() throws IOException {
        world = Files.createTempDirectory("lass-reference-fuzz");
        out = Files.createDirectory(world.resolve("out"));
        try (Stream<Path> files = Files.list(Fuzz.PROJECT.resolve("src/test/resources/reference"))) {
            files.filter(p -> NAME.matcher(p.getFileName().toString()).matches()).sorted().forEach(IMAGES::add);
        }
    }

    @AfterContainer
    static void removeWorld() throws IOException {
        Fuzz.writeTally("references");
        Fuzz.clear(world);
        Files.delete(world);
    }

    record Case(int image, Op op, long seed) {
        @Override
        public String toString() {
            return "reference " + IMAGES.get(image).getFileName() + " " + op + " seed " + seed;
        }
    }

    @Provide
    Arbitrary<Case> cases() {
        return Combinators.combine(Arbitraries.integers().between(0, IMAGES.size() - 1), Arbitraries.of(Op.class),
            Arbitraries.longs()).as(Case::new);
    }

    @Property(tries = 200, seed = "15", shrinking = ShrinkingMode.OFF, edgeCases = EdgeCasesMode.NONE)
    void mutatedReferencesCompareOrFailInOneLine(@ForAll("cases") Case c) throws IOException {
        Random random = new Random(c.seed());
        Path source = IMAGES.get(c.image());
        Matcher m = NAME.matcher(source.getFileName().toString());
        m.matches();
        byte[] bytes = Files.readAllBytes(source);
        StringBuilder what = new StringBuilder();
        byte[] mutated = switch (c.op()) {
            case TRUNCATE -> Fuzz.truncate(bytes, random, what);
            case RANDOM_BYTES -> Fuzz.randomBytes(bytes, random, what);
            default -> mutateChunks(bytes, c.op(), random, what);
        };
        Path mutant = world.resolve("fuzz.png");
        Files.write(mutant, mutated);
        String description = c + ": " + what;
        try {
            // render SCENE -resolution W H -aa 0 0 -sampler bucket -threads 1 -v 0 --reference MUTANT -o x.png
            ImageSettings image = Jobs.image(Integer.parseInt(m.group(2)), Integer.parseInt(m.group(3)), 0, 0)
                .withSampler("bucket").withThreads(1);
            Fuzz.Outcome r = Fuzz.render(description, Jobs.of(m.group(1) + ".sc").withImage(image)
                .withOutputs(Jobs.writing(out.resolve("x.png")).withReference(mutant)));
            Fuzz.tally("references", r);
            Fuzz.check(description, r, out, world, mutant, Fuzz.IMAGE, "x.png");
        } finally {
            Files.deleteIfExists(mutant);
            Fuzz.clear(out);
        }
    }

    /** The PNG as its signature and chunks (length, type, data, CRC each). */
    static List<byte[]> chunks(byte[] png) {
        List<byte[]> chunks = new ArrayList<>();
        chunks.add(Arrays.copyOf(png, 8));
        ByteBuffer b = ByteBuffer.wrap(png);
        int at = 8;
        while (at + 12 <= png.length) {
            int length = b.getInt(at);
            if (length < 0 || at + 12 + length > png.length) {
                break;
            }
            chunks.add(Arrays.copyOfRange(png, at, at + 12 + length));
            at += 12 + length;
        }
        return chunks;
    }

    static byte[] mutateChunks(byte[] png, Op op, Random random, StringBuilder what) throws IOException {
        List<byte[]> chunks = chunks(png);
        int n = chunks.size() - 1;
        int a = 1 + random.nextInt(n);
        int b = 1 + random.nextInt(n);
        switch (op) {
            case DELETE_CHUNK -> {
                what.append("deleted chunk ").append(a).append(' ').append(type(chunks.get(a)));
                chunks.remove(a);
            }
            case DUPLICATE_CHUNK -> {
                what.append("duplicated chunk ").append(a).append(' ').append(type(chunks.get(a)));
                chunks.add(a, chunks.get(a));
            }
            case SWAP_CHUNKS -> {
                what.append("swapped chunks ").append(a).append(" and ").append(b);
                byte[] t = chunks.get(a);
                chunks.set(a, chunks.get(b));
                chunks.set(b, t);
            }
            case HEADER_NUMBERS -> {
                byte[] header = chunks.get(1).clone();
                ByteBuffer h = ByteBuffer.wrap(header);
                int field = random.nextInt(4);
                int value = ODD_INTS[random.nextInt(ODD_INTS.length)];
                what.append("IHDR field ").append(new String[] {"width", "height", "bit depth", "colour type"}[field])
                    .append(" = ").append(value);
                if (field < 2) {
                    h.putInt(8 + 4 * field, value);
                } else {
                    header[16 + field - 2] = (byte) value;
                }
                CRC32 crc = new CRC32();
                crc.update(header, 4, header.length - 8);
                h.putInt(header.length - 4, (int) crc.getValue());
                chunks.set(1, header);
            }
            default -> throw new IllegalArgumentException(op.toString());
        }
        ByteArrayOutputStream outBytes = new ByteArrayOutputStream();
        for (byte[] chunk : chunks) {
            outBytes.write(chunk);
        }
        return outBytes.toByteArray();
    }

    private static String type(byte[] chunk) {
        return chunk.length >= 8 ? new String(chunk, 4, 4, java.nio.charset.StandardCharsets.US_ASCII) : "?";
    }
}
