package org.lass.fuzz;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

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
import org.lass.render.RenderJob;
import org.lass.sampling.Policies;
import org.lass.testkit.Jobs;

/**
 * Mutations of every shipped scene ({@code scenes/}, {@code scenes/hard/} and the test resource
 * scenes), rendered at a tiny size through the command line. See {@link Fuzz} for the oracle and
 * docs/robustness.md for the figures. {@code -Dlass.fuzz.tries=N} runs N cases instead.
 */
@AddLifecycleHook(Fuzz.Tries.class)
class SceneFuzzTest {
    /** What a case does to its scene. */
    enum Op {
        TRUNCATE, RANDOM_BYTES, DELETE_LINES, DUPLICATE_LINE, SWAP_LINES, REPLACE_NUMBERS, REPLACE_NUMBERS_AGAIN,
        INCLUDE_SELF, INCLUDE_CYCLE, INCLUDE_MISSING, BAD_TEXTURE, BAD_LIGHT_MAP
    }

    /**
     * Render settings a case uses: tiny, and each of lass's main paths. As flags, after
     * {@code -resolution 8 6 -threads 1 -v 0}: {@code -aa 0 1}; {@code -aa 0 0 -sampler bucket};
     * {@code -aa 0 1 --policy contrast}; {@code -aa 0 1 --policy oracle};
     * {@code -aa -1 1 --policy full -filter gaussian}.
     */
    static final List<RenderJob> RENDERS = List.of(
        RenderJob.of(Path.of("")).withImage(tiny(0, 1)),
        RenderJob.of(Path.of("")).withImage(tiny(0, 0).withSampler("bucket")),
        RenderJob.of(Path.of("")).withImage(tiny(0, 1)).withPolicy(Jobs.policy(Policies.CONTRAST)),
        RenderJob.of(Path.of("")).withImage(tiny(0, 1)).withPolicy(Jobs.policy(Policies.ORACLE)),
        RenderJob.of(Path.of("")).withImage(tiny(-1, 1).withFilter("gaussian")).withPolicy(Jobs.policy(Policies.FULL)));

    private static ImageSettings tiny(int aaMin, int aaMax) {
        return Jobs.image(8, 6, aaMin, aaMax).withThreads(1);
    }

    private static final Pattern TEXTURE = Pattern.compile("texture\\s+\"([^\"]+)\"");

    static Path world;
    static Path out;
    static final List<Path> SCENES = new ArrayList<>();

    @BeforeContainer
    static void copyScenes() throws IOException {
        world = Files.createTempDirectory("lass-scene-fuzz");
        out = Files.createDirectory(world.resolve("out"));
        Fuzz.copyTree(Fuzz.PROJECT.resolve("scenes"), world.resolve("scenes"));
        Fuzz.copyTree(Fuzz.PROJECT.resolve("src/test/resources/scenes"), world.resolve("test-scenes"));
        try (Stream<Path> files = Files.walk(world)) {
            files.filter(p -> p.toString().endsWith(".sc") || p.toString().endsWith(".java")).sorted().forEach(SCENES::add);
        }
    }

    @AfterContainer
    static void removeWorld() throws IOException {
        Fuzz.writeTally("scenes");
        Fuzz.clear(world);
        Files.delete(world);
    }

    /** One case: which scene, what is done to it, the seed of the details, and the render settings. */
    record Case(int scene, Op op, long seed, int render) {
        Path source() {
            return SCENES.get(scene);
        }

        @Override
        public String toString() {
            return "scene " + world.relativize(source()) + " " + op + " seed " + seed + " render " + render;
        }
    }

    @Provide
    Arbitrary<Case> cases() {
        return Combinators.combine(Arbitraries.integers().between(0, SCENES.size() - 1), Arbitraries.of(Op.class),
            Arbitraries.longs(), Arbitraries.integers().between(0, RENDERS.size() - 1)).as(Case::new);
    }

    @Property(tries = 250, seed = "15", shrinking = ShrinkingMode.OFF, edgeCases = EdgeCasesMode.NONE)
    void mutatedScenesRenderOrFailInOneLine(@ForAll("cases") Case c) throws IOException {
        Random random = new Random(c.seed());
        Path source = c.source();
        String extension = source.toString().endsWith(".java") ? ".java" : ".sc";
        Path folder = source.getParent();
        Path mutant = folder.resolve("fuzz_mutant" + extension);
        List<Path> made = new ArrayList<>(List.of(mutant));
        StringBuilder what = new StringBuilder();
        byte[] bytes = Files.readAllBytes(source);
        String text = new String(bytes, StandardCharsets.UTF_8);
        boolean sc = extension.equals(".sc");
        byte[] result = switch (c.op()) {
            case TRUNCATE -> Fuzz.truncate(bytes, random, what);
            case RANDOM_BYTES -> Fuzz.randomBytes(bytes, random, what);
            case DELETE_LINES -> utf8(Fuzz.deleteLines(text, random, what));
            case DUPLICATE_LINE -> utf8(Fuzz.duplicateLine(text, random, what));
            case SWAP_LINES -> utf8(Fuzz.swapLines(text, random, what));
            case REPLACE_NUMBERS, REPLACE_NUMBERS_AGAIN -> utf8(Fuzz.replaceNumbers(text, random, what));
            case INCLUDE_SELF -> utf8(Fuzz.insertLine(text, include(sc, mutant.getFileName().toString()), random, what));
            case INCLUDE_MISSING -> utf8(Fuzz.insertLine(text, include(sc, "fuzz_missing.sc"), random, what));
            case INCLUDE_CYCLE -> {
                Path partner = folder.resolve("fuzz_partner.sc");
                Files.writeString(partner, "% includes the mutant back\ninclude \"" + mutant.getFileName() + "\"\n");
                made.add(partner);
                yield utf8(Fuzz.insertLine(text, include(sc, partner.getFileName().toString()), random, what));
            }
            case BAD_TEXTURE -> badTexture(text, folder, random, what, made);
            case BAD_LIGHT_MAP -> sc ? badLightMap(text, folder, random, what, made)
                : utf8(Fuzz.replaceNumbers(text, random, what));
        };
        Files.write(mutant, result);
        String description = c + ": " + what;
        try {
            Fuzz.Outcome r = Fuzz.render(description, RENDERS.get(c.render()).withScene(mutant)
                .withOutputs(Jobs.writing(out.resolve("x.png"))));
            Fuzz.tally("scenes", r);
            Fuzz.check(description, r, out, folder, mutant, Fuzz.IMAGE, "x.png");
        } finally {
            for (Path p : made) {
                Files.deleteIfExists(p);
            }
            Fuzz.clear(out);
        }
    }

    /** A Radiance HDR image of 4x2 pixels, stored flat (Sunflow reads sides below 8 without run lengths). */
    static byte[] hdrImage() {
        byte[] header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 4\n".getBytes(StandardCharsets.US_ASCII);
        byte[] image = java.util.Arrays.copyOf(header, header.length + 4 * 8);
        for (int i = header.length; i < image.length; i += 4) {
            image[i] = 100;
            image[i + 1] = 110;
            image[i + 2] = 120;
            image[i + 3] = (byte) 128;
        }
        return image;
    }

    /** Adds an image-based light whose HDR map is broken (truncated, bytes changed, header numbers, noise). */
    private static byte[] badLightMap(String text, Path folder, Random random, StringBuilder what, List<Path> made)
        throws IOException {
        Path map = folder.resolve("fuzz_light.hdr");
        made.add(map);
        byte[] image = hdrImage();
        byte[] bad = switch (random.nextInt(5)) {
            case 0 -> Fuzz.truncate(image, random, what);
            case 1 -> Fuzz.randomBytes(image, random, what);
            case 2 -> utf8(Fuzz.replaceNumbers(new String(image, StandardCharsets.ISO_8859_1), random, what));
            case 3 -> image;
            default -> {
                byte[] noise = new byte[1 + random.nextInt(2048)];
                random.nextBytes(noise);
                what.append("random bytes (").append(noise.length).append(")");
                yield noise;
            }
        };
        Files.write(map, bad);
        what.append(" in an HDR light map");
        return utf8(Fuzz.insertLine(text, "light { type ibl image \"" + map.getFileName() + "\" center 0 -1 0 up 0 0 1"
            + " lock true samples 4 }", random, what));
    }

    private static byte[] utf8(String text) {
        return text.getBytes(StandardCharsets.UTF_8);
    }

    private static String include(boolean sc, String name) {
        return sc ? "include \"" + name + "\"" : "include(\"" + name + "\");";
    }

    /**
     * Points one texture of the scene at a broken copy (truncated, bytes changed, or not an image at
     * all); a scene without textures gets a textured shader on its first line instead.
     */
    private static byte[] badTexture(String text, Path folder, Random random, StringBuilder what, List<Path> made)
        throws IOException {
        Matcher m = TEXTURE.matcher(text);
        List<int[]> spans = new ArrayList<>();
        while (m.find()) {
            spans.add(new int[] {m.start(1), m.end(1)});
        }
        Path broken = folder.resolve("fuzz_texture.png");
        made.add(broken);
        byte[] original = Files.readAllBytes(Fuzz.PROJECT.resolve("scenes/textures/checker.png"));
        int[] span = spans.isEmpty() ? null : spans.get(random.nextInt(spans.size()));
        if (span != null) {
            Path texture = folder.resolve(text.substring(span[0], span[1]));
            if (Files.isRegularFile(texture)) {
                original = Files.readAllBytes(texture);
            }
        }
        byte[] bad = switch (random.nextInt(4)) {
            case 0 -> Fuzz.truncate(original, random, what);
            case 1 -> Fuzz.randomBytes(original, random, what);
            case 2 -> ReferenceFuzzTest.mutateChunks(original, ReferenceFuzzTest.Op.HEADER_NUMBERS, random, what);
            default -> {
                byte[] noise = new byte[1 + random.nextInt(4096)];
                random.nextBytes(noise);
                what.append("random bytes (").append(noise.length).append(")");
                yield noise;
            }
        };
        Files.write(broken, bad);
        what.append(" in the texture");
        if (span == null) {
            String shader = text.contains("public void build()") ? "" : "shader { name fuzz_tex type diffuse texture \""
                + broken.getFileName() + "\" }";
            what.append(", new shader line");
            return (shader + "\n" + text).getBytes(StandardCharsets.UTF_8);
        }
        return (text.substring(0, span[0]) + broken.getFileName() + text.substring(span[1])).getBytes(StandardCharsets.UTF_8);
    }
}
