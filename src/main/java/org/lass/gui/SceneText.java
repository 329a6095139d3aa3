package org.lass.gui;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.lass.scene.LoadedScene;
import org.lass.scene.SceneException;
import org.lass.scene.SceneLoader;

/**
 * The editor's text of a scene at one moment, ready to build: Sunflow reads scenes from files,
 * so the text is written to a hidden temporary file beside the scene (includes and textures
 * resolve as for the file itself; the system's temp folder for an untitled or read-only one),
 * loaded with {@link SceneLoader} and deleted. Messages name the scene, not the temporary file;
 * {@link #lineOf} finds the line a message names.
 *
 * @param file the scene's file, or null while untitled
 * @param text the source
 * @param extension {@code sc} or {@code java} (how the text is parsed)
 */
public record SceneText(Path file, String text, String extension) {
    private static final Pattern LINE = Pattern.compile("(?:, line|at line) (\\d+)");
    private static final Pattern UNRECOGNISED = Pattern.compile("[Uu]nrecognized token ([^\\s;,]+)");

    public SceneText {
        if (text == null) {
            throw new IllegalArgumentException("no scene text");
        }
        extension = extension == null ? "sc" : extension.toLowerCase(Locale.ROOT);
        if (!extension.equals("sc") && !extension.equals("java")) {
            throw new IllegalArgumentException("the editor builds .sc and .java scenes, not ." + extension);
        }
    }

    /** The text of a file, parsed as its extension says. */
    public static SceneText of(Path file, String text) {
        return new SceneText(file, text, extensionOf(file));
    }

    /** {@code sc} or {@code java} from a file name; {@code sc} for anything else. */
    static String extensionOf(Path file) {
        String name = file == null ? "" : file.getFileName().toString().toLowerCase(Locale.ROOT);
        return name.endsWith(".java") ? "java" : "sc";
    }

    /** The name shown in titles and messages. */
    public String name() {
        return file == null ? "untitled." + extension : file.getFileName().toString();
    }

    /** Builds the scene. @throws SceneException with the problem (and line) in terms of this scene */
    public LoadedScene load() {
        return withFile(SceneLoader::load);
    }

    /**
     * Runs {@code body} on the text written to a hidden temporary file (includes and textures
     * resolve as for the scene's own file), deleted when it returns: a render job reads its scene
     * from a file. A problem that names the temporary file is a {@link SceneException} naming this
     * scene instead.
     */
    public <T> T withFile(java.util.function.Function<Path, T> body) {
        Path temp;
        try {
            temp = writeTemp();
        } catch (IOException e) {
            throw new SceneException("cannot write the scene text to a temporary file: " + e.getMessage(), e);
        }
        try {
            return body.apply(temp);
        } catch (SceneException e) {
            throw new SceneException(rename(e.getMessage(), temp), e);
        } catch (RuntimeException e) {
            String renamed = rename(e.getMessage(), temp);
            if (renamed != null && !renamed.equals(e.getMessage())) {
                throw new SceneException(renamed, e);
            }
            throw e;
        } finally {
            try {
                Files.deleteIfExists(temp);
            } catch (IOException ignored) {
                // A leftover hidden temp file is harmless; the next build writes another.
            }
        }
    }

    private Path writeTemp() throws IOException {
        String base = file == null ? "untitled" : file.getFileName().toString().replaceFirst("\\.[^.]*$", "");
        Path folder = file == null ? null : file.toAbsolutePath().getParent();
        byte[] bytes = text.getBytes(StandardCharsets.UTF_8);
        if (folder != null && Files.isDirectory(folder) && Files.isWritable(folder)) {
            try {
                Path temp = Files.createTempFile(folder, "." + base + ".build-", "." + extension);
                Files.write(temp, bytes);
                return temp;
            } catch (IOException e) {
                // Fall back to the temp folder below.
            }
        }
        Path temp = Files.createTempFile("lass-" + base + "-", "." + extension);
        Files.write(temp, bytes);
        return temp;
    }

    /** A message with the temporary file's names replaced by the scene's. */
    String rename(String message, Path temp) {
        if (message == null) {
            return null;
        }
        String shown = file == null ? name() : file.toString();
        return message.replace(temp.toAbsolutePath().toString(), shown).replace(temp.toString(), shown)
                .replace(temp.getFileName().toString(), name());
    }

    /**
     * The line a loader message is about in {@code source}: the line it names, else, for
     * Sunflow's "Unrecognized token X" (which it prints without a line), the first line outside
     * a comment where X stands as a word; 0 when unknown.
     */
    public static int lineOf(String message, String source) {
        int named = lineOf(message);
        if (named > 0 || message == null || source == null) {
            return named;
        }
        Matcher m = UNRECOGNISED.matcher(message);
        if (!m.find()) {
            return 0;
        }
        Pattern word = Pattern.compile("(^|\\s)" + Pattern.quote(m.group(1)) + "(\\s|$)");
        String[] lines = source.split("\\R", -1);
        for (int i = 0; i < lines.length; i++) {
            String line = lines[i].strip();
            if (!line.startsWith("%") && !line.startsWith("//") && word.matcher(line).find()) {
                return i + 1;
            }
        }
        return 0;
    }

    /** The first line number a loader message names ("FILE, line N", "at line N"), or 0. */
    public static int lineOf(String message) {
        if (message == null) {
            return 0;
        }
        Matcher m = LINE.matcher(message);
        return m.find() ? Integer.parseInt(m.group(1)) : 0;
    }
}
