package org.lass.gui;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.lass.image.ImageIo;
import org.lass.io.AtomicFile;
import org.lass.testkit.ProjectDir;

/**
 * Writes the pictures of {@code docs/preview.md}: the real-window tour of {@link PreviewWindowTest}
 * ({@link PreviewScreenshotMain} {@code --tour} in a child JVM on an X server, {@link TestDisplay})
 * on the demo scene, the screenshots checked as the tour test checks its own, then copied to
 * {@code -Dlass.screenshots=DIR} (default {@code target/preview-screenshots}) with the manifest
 * {@link PreviewDocsTest} reads. Not part of the suite (its name does not end in {@code Test}: two
 * renders of the demo scene take minutes); run it with {@link PreviewDocsTest#REGENERATE}.
 */
class PreviewScreenshots {
    /** The scene the pictures show, relative to the project folder. */
    static final String SCENE = "scenes/gumbo_teapot.sc";
    /** The comparison's two sides: the policy rendered first (A) and {@code --learn} (B). */
    static final String POLICY_A = "contrast";
    static final String POLICY_B = "learn";
    /**
     * The image's size: large enough that {@code --learn}'s probe finds the learning pays (at the
     * demo's 400x225 it leaves the image to Sunflow's rule, and the inspector would show no model),
     * small enough to fit the window about 1:1.
     */
    static final int WIDTH = 800;
    static final int HEIGHT = 450;
    /** The pixel inspected in B: on the green elephant, beside the yellow one's head. */
    static final int INSPECT_X = 472;
    static final int INSPECT_Y = 224;
    /** The tour: the camera edit, the comparison, the pixel inspected (of B), the size and the window. */
    static final List<String> TOUR = List.of("--tour", "--edit", "fov 38", "fov 44", "--policy", POLICY_A,
        "--compare", POLICY_B, "--inspect", "" + INSPECT_X, "" + INSPECT_Y, "--inspect-b", "-resolution", "" + WIDTH,
        "" + HEIGHT, "-threads", "2", "--window", "1280", "860");
    /** Three renders of the demo scene (Render, then A and B) on a shared 2-core machine, with room to spare. */
    private static final long TIMEOUT_SECONDS = 1500;

    @Test
    void writeTheDocumentationScreenshots() throws Exception {
        Path target = ProjectDir.resolve(System.getProperty("lass.screenshots", "target/preview-screenshots"));
        Path work = ProjectDir.resolve("target/preview-screenshots-work");
        if (Files.isDirectory(work)) {
            // An earlier run's shots must not stand in for this run's.
            try (var old = Files.list(work)) {
                for (Path f : old.toList()) {
                    Files.delete(f);
                }
            }
        }
        Files.createDirectories(work);
        Path scene = ProjectDir.resolve(SCENE);
        String output;
        try (TestDisplay screen = TestDisplay.find()) {
            if (screen.unavailable != null) {
                throw new AssertionError("cannot take screenshots: " + screen.unavailable);
            }
            // In the project folder with the scene's relative name, as a user starts it: the window shows that name.
            output = screen.runScreenshotMain(ProjectDir.path().toAbsolutePath(), Path.of(SCENE), work.toAbsolutePath(), TOUR,
                true, work.resolve("tour.log"), TIMEOUT_SECONDS);
        }
        // What the tour test checks, on this scene: the edit rendered and fitted, the broken line, the
        // comparison of the two policies, the wipe on screen as composed, the inspector's report.
        assertTrue(output.contains("status: done"), output);
        assertTrue(output.contains("broken line: 3, highlighted line: 3"), output);
        String a = PreviewChoice.named(POLICY_A).describe();
        String b = PreviewChoice.learn().describe();
        assertTrue(output.contains("compare: A " + a + ": done") && output.contains("B " + b + ": done"), output);
        PreviewWindowTest.checkZoomed(work, "tour-fit", ImageIo.readImage(work.resolve("rendered.png")));
        PreviewWindowTest.checkZoomed(work, "tour-wipe", ImageIo.readImage(work.resolve("tour-wipe-picture.png")));
        String inspected = Files.readString(work.resolve("tour-inspect.txt"));
        assertTrue(inspected.startsWith("pixel (" + INSPECT_X + ", " + INSPECT_Y + ")") && inspected.contains("level 0 node"),
            inspected);

        Files.createDirectories(target);
        String[][] pictures = {{"doc-editor.png", "preview-editor.png"}, {"doc-compare.png", "preview-compare.png"},
            {"doc-inspector.png", "preview-inspector.png"}};
        for (String[] p : pictures) {
            BufferedImage shot = ImageIo.readImage(work.resolve(p[0]));
            assertTrue(shot.getWidth() >= 1200, p[0] + " is " + shot.getWidth() + " pixels wide");
            Files.copy(work.resolve(p[0]), target.resolve(p[1]), StandardCopyOption.REPLACE_EXISTING);
        }
        List<String> manifest = new ArrayList<>();
        manifest.add("# Written by " + PreviewScreenshots.class.getName() + " (" + PreviewDocsTest.REGENERATE + ");"
            + " checked by PreviewDocsTest.");
        manifest.add("scene: " + SCENE);
        manifest.add("tour: " + String.join(" ", TOUR));
        for (String file : PreviewDocsTest.sceneFiles(scene)) {
            manifest.add("file: " + file);
        }
        manifest.add("A: " + a);
        manifest.add("B: " + b);
        // What the window said, for whoever writes the captions (times vary from run to run).
        for (String line : output.split("\\R")) {
            if (line.startsWith("status: ") || line.startsWith("compare: ") || line.startsWith("build error: ")) {
                manifest.add("shown " + line);
            }
        }
        manifest.add("inspected: " + inspected.lines().findFirst().orElse(""));
        AtomicFile.writeString(target.resolve(PreviewDocsTest.MANIFEST), String.join("\n", manifest) + "\n",
            "screenshot manifest");
        System.out.println("wrote " + PreviewDocsTest.PICTURES + " and " + PreviewDocsTest.MANIFEST + " to " + target);
    }
}
