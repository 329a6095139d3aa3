package org.lass.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;
import org.lass.io.Sha256;
import org.lass.testkit.ProjectDir;

/**
 * The preview's pictures in {@code docs/images/} are what the window shows today: written by
 * {@link PreviewScreenshots} (the real-window tour on the demo scene) together with a manifest,
 * {@code docs/images/preview-shots.txt}, of what they were made from. This fails, without a
 * display, when the scene files they show changed since, when a policy the pictures name is now
 * described otherwise, or when {@code docs/preview.md} names a picture or a scene file that is not
 * there; the fix is to run {@link #REGENERATE} and read the captions again.
 */
class PreviewDocsTest {
    /** The one command that writes the pictures and the manifest. */
    static final String REGENERATE = "mvn -B -q verify -Dtest=PreviewScreenshots -Dlass.screenshots=docs/images";
    /** The manifest beside the pictures. */
    static final String MANIFEST = "preview-shots.txt";
    /** The pictures, as docs/preview.md names them. */
    static final List<String> PICTURES = List.of("preview-editor.png", "preview-compare.png", "preview-inspector.png");

    private static final Pattern INCLUDE = Pattern.compile("(?m)^\\s*include\\s+\"?([^\"\\s]+)\"?");

    @Test
    void picturesAreOfTheSceneAndPoliciesAsTheyAreNow() throws IOException {
        Path images = ProjectDir.resolve("docs/images");
        Path manifest = images.resolve(MANIFEST);
        assertTrue(Files.isRegularFile(manifest), manifest + " is missing: run " + REGENERATE);
        Map<String, String> recorded = new LinkedHashMap<>();
        List<String> files = new ArrayList<>();
        for (String line : Files.readAllLines(manifest)) {
            int colon = line.indexOf(": ");
            if (colon > 0) {
                String key = line.substring(0, colon);
                String value = line.substring(colon + 2);
                if (key.equals("file")) {
                    files.add(value);
                } else {
                    recorded.put(key, value);
                }
            }
        }
        Path scene = ProjectDir.resolve(recorded.get("scene"));
        assertEquals(sceneFiles(scene), files, "the scene's files changed since the pictures were made: run "
            + REGENERATE);
        assertEquals(PreviewChoice.named(PreviewScreenshots.POLICY_A).describe(), recorded.get("A"),
            "policy A is described otherwise now: run " + REGENERATE);
        assertEquals(PreviewChoice.learn().describe(), recorded.get("B"), "policy B is described otherwise now: run "
            + REGENERATE);
        for (String picture : PICTURES) {
            assertTrue(Files.isRegularFile(images.resolve(picture)), picture + " is missing: run " + REGENERATE);
        }
    }

    /** docs/preview.md shows the pictures and names only scene files that exist. */
    @Test
    void previewPageNamesWhatExists() throws IOException {
        String page = Files.readString(ProjectDir.resolve("docs/preview.md"));
        for (String picture : PICTURES) {
            assertTrue(page.contains("(images/" + picture + ")"), "docs/preview.md does not show " + picture);
        }
        Matcher sc = Pattern.compile("\\b([a-z_]+\\.sc)\\b").matcher(page);
        while (sc.find()) {
            String name = sc.group(1);
            if (!name.equals("edited.sc")) {
                assertTrue(Files.isRegularFile(ProjectDir.resolve("scenes").resolve(name)),
                    "docs/preview.md names " + name + ", which scenes/ does not have");
            }
        }
        assertTrue(page.contains(REGENERATE), "docs/preview.md should give the command that makes its pictures");
    }

    /**
     * The scene file and every file it includes, recursively, each as {@code PATH SHA-256} with the
     * path relative to the project folder, in the order they are included.
     */
    static List<String> sceneFiles(Path scene) throws IOException {
        List<String> out = new ArrayList<>();
        addFile(scene, out, new ArrayList<>());
        return out;
    }

    private static void addFile(Path file, List<String> out, List<Path> seen) throws IOException {
        Path normal = file.toAbsolutePath().normalize();
        if (seen.contains(normal)) {
            return;
        }
        seen.add(normal);
        byte[] bytes = Files.readAllBytes(normal);
        Path root = ProjectDir.path().toAbsolutePath().normalize();
        String name = normal.startsWith(root) ? root.relativize(normal).toString() : normal.toString();
        out.add(name + " " + Sha256.hex(Sha256.digest().digest(bytes)));
        Matcher m = INCLUDE.matcher(new String(bytes, java.nio.charset.StandardCharsets.UTF_8));
        while (m.find()) {
            addFile(normal.resolveSibling(m.group(1)), out, seen);
        }
    }
}
