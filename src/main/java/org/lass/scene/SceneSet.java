package org.lass.scene;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.Charset;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.util.ArrayList;
import java.util.List;

import org.lass.io.Sha256;

/**
 * The files a scene reads, which a model learned on it depends on: its main file, every
 * {@code .sc} file it includes (in the order they were parsed) and every texture or image file
 * its shaders, modifiers and lights load. {@link #hash} is what a model store keys the scene by.
 *
 * <p>The camera and the frame are set aside where the format lets them be: of a {@code .sc} main
 * file the tokens are hashed (as Sunflow's tokenizer splits them, so {@code %} and {@code #}
 * comments and whitespace do not count) without its top-level {@code camera { ... }} and
 * {@code image { ... }} blocks (the image settings a model depends on, aa depths, filter and
 * samples, are keyed as the render applies them, not as the file spells them, and the resolution is
 * not keyed). Two views of one set in two main files therefore share a key. Included files and
 * textures count by their bytes; their paths do not, so a copy of the scene's folder keys the
 * same. A {@code .java} scene's camera is code, not separable: its source is hashed whole, so each
 * {@code .java} file keys its own set, and the frames of one animation share it. A {@code .sca} or
 * {@code .scb} main file is hashed whole too.
 *
 * @param main the main scene file
 * @param cameraSeparable whether the main file's camera is set aside ({@code .sc})
 * @param includes the included {@code .sc} files, in parse order
 * @param textures the texture and image files the scene loads, by resolved name, sorted
 */
public record SceneSet(Path main, boolean cameraSeparable, List<Path> includes, List<Path> textures) {
    /** Version of the hash's layout: a change of layout must not reuse older keys. */
    static final String LAYOUT = "lass scene set 1";

    public SceneSet {
        includes = List.copyOf(includes);
        textures = List.copyOf(textures);
    }

    /**
     * Lower-case hex SHA-256 of the set: the main file (its camera and image blocks aside when
     * {@link #cameraSeparable}), then each include's and each texture's bytes.
     *
     * @throws UncheckedIOException when a file of the set can no longer be read
     */
    public String hash() {
        MessageDigest digest = Sha256.digest();
        update(digest, LAYOUT);
        try {
            byte[] main = Files.readAllBytes(this.main);
            if (cameraSeparable) {
                update(digest, "main sc without camera and image");
                update(digest, withoutCameraAndImage(new String(main, Charset.defaultCharset())));
            } else {
                update(digest, "main bytes");
                update(digest, Sha256.hex(main));
            }
            for (Path include : includes) {
                update(digest, "include");
                update(digest, Sha256.hex(Files.readAllBytes(include)));
            }
            // Textures by their content's hash, sorted: their resolved names depend on the folder.
            List<String> textureHashes = new ArrayList<>();
            for (Path texture : textures) {
                textureHashes.add(Sha256.hex(Files.readAllBytes(texture)));
            }
            textureHashes.sort(null);
            for (String texture : textureHashes) {
                update(digest, "texture");
                update(digest, texture);
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read a file of the scene " + this.main + " again: " + e.getMessage(), e);
        }
        return Sha256.hex(digest);
    }

    /** One line: the main file, how it counts, and how many includes and textures. */
    public String describe() {
        return main.getFileName() + (cameraSeparable ? " (camera aside)" : " (whole)") + ", " + includes.size()
            + (includes.size() == 1 ? " include, " : " includes, ") + textures.size()
            + (textures.size() == 1 ? " texture" : " textures");
    }

    /**
     * The tokens of a {@code .sc} file's text, one a line, without its comments and its top-level
     * {@code camera} and {@code image} blocks (each the name, then a braced block, to its matching brace).
     */
    static String withoutCameraAndImage(String text) {
        List<String> tokens = new ArrayList<>();
        for (String line : text.split("\r\n|\r|\n", -1)) {
            tokens.addAll(SceneFileLines.tokens(line));
        }
        StringBuilder kept = new StringBuilder();
        int depth = 0;
        for (int i = 0; i < tokens.size(); i++) {
            String token = tokens.get(i);
            if (depth == 0 && (token.equals("camera") || token.equals("image")) && i + 1 < tokens.size()
                && tokens.get(i + 1).equals("{")) {
                int inner = 0;
                int j = i + 1;
                for (; j < tokens.size(); j++) {
                    inner += tokens.get(j).equals("{") ? 1 : tokens.get(j).equals("}") ? -1 : 0;
                    if (inner == 0) {
                        break;
                    }
                }
                i = j;
                continue;
            }
            depth += token.equals("{") ? 1 : token.equals("}") ? -1 : 0;
            kept.append(token).append('\n');
        }
        return kept.toString();
    }

    /** The set of a scene just loaded on this thread: {@code parsed} are the {@code .sc} files its parse read. */
    static SceneSet of(Path main, String extension, List<String> parsed, java.util.Collection<String> textures) {
        List<Path> includes = new ArrayList<>();
        for (String file : parsed) {
            includes.add(Path.of(file));
        }
        if (extension.equals("sc") && !includes.isEmpty()) {
            includes.remove(0); // the main file's own parse comes first
        }
        List<Path> images = new ArrayList<>();
        for (String texture : new java.util.TreeSet<>(textures)) {
            images.add(Path.of(texture));
        }
        return new SceneSet(main, extension.equals("sc"), includes, images);
    }

    private static void update(MessageDigest digest, String text) {
        byte[] bytes = text.getBytes(StandardCharsets.UTF_8);
        digest.update(Integer.toString(bytes.length).getBytes(StandardCharsets.US_ASCII));
        digest.update((byte) '\n');
        digest.update(bytes);
    }
}
