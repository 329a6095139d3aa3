package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.lass.testkit.Args.concat;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.io.Sha256;
import org.lass.testkit.CliRun;
import org.lass.testkit.ProjectDir;

/**
 * Every shipped scene renders the same pixels as when the hashes were recorded, under Sunflow's
 * own sampler, each built-in policy, a learned model, {@code --learn} and Spark in local mode: the
 * check that a change of the house (types, packages, front ends) changes no image. The hashes are
 * of the decoded pixels, in {@code src/test/resources/golden/renders.sha256}; a change that means
 * to change images rewrites them with {@code -Dlass.updateGolden=true} and says why in its commit.
 */
class GoldenRenderTest {
    static final Path GOLDEN = ProjectDir.resolve("src/test/resources/golden/renders.sha256");
    static final List<String> SCENES = List.of("edges.sc", "flat_room.sc", "glass.sc", "gumbo_teapot.sc",
        "gumbo_view_high.sc", "gumbo_view_side.sc", "include_main.sc", "include_textured.sc", "interior.sc",
        "spheres.java", "still_life.sc", "textured_plane.sc", "turntable.java");
    static final String MODEL = "models/general-context-reptree-t0.05.model";
    /** Small, so that 13 scenes in 7 ways stay within a minute or two; --learn needs room for patches. */
    static final List<String> SMALL = List.of("-resolution", "64", "36", "-aa", "0", "2", "-threads", "2", "-v", "0");
    static final List<String> LEARN_SIZE = List.of("-resolution", "128", "72", "-aa", "0", "2", "-threads", "2", "-v",
        "0");

    @TempDir
    Path folder;

    /** Mode name to the flags after the scene. */
    static Map<String, List<String>> modes() {
        Map<String, List<String>> m = new LinkedHashMap<>();
        m.put("sunflow", concat(SMALL, List.of("-sampler", "bucket")));
        m.put("contrast", concat(SMALL, List.of("--policy", "contrast")));
        m.put("full", concat(SMALL, List.of("--policy", "full")));
        m.put("oracle", concat(SMALL, List.of("--policy", "oracle")));
        m.put("adaptive", concat(SMALL, List.of("--adaptive", ProjectDir.resolve(MODEL).toString())));
        m.put("learn", concat(LEARN_SIZE, List.of("--learn", "--learn-share", "0.2")));
        return m;
    }

    @Test
    void everyShippedSceneRendersTheRecordedPixels() throws IOException {
        Map<String, String> now = new LinkedHashMap<>();
        for (String scene : SCENES) {
            for (Map.Entry<String, List<String>> mode : modes().entrySet()) {
                now.put(scene + " " + mode.getKey(), render("render", scene, mode.getKey(), mode.getValue()));
            }
        }
        // Spark in local mode: one job per scene costs seconds, so three scenes of different kinds.
        for (String scene : List.of("gumbo_teapot.sc", "include_textured.sc", "spheres.java")) {
            now.put(scene + " spark-adaptive", render("spark", scene, "spark-adaptive", concat(SMALL,
                List.of("--adaptive", ProjectDir.resolve(MODEL).toString(), "--master", "local[2]"))));
        }
        if (Boolean.getBoolean("lass.updateGolden")) {
            StringBuilder text = new StringBuilder();
            now.forEach((k, v) -> text.append(k).append(' ').append(v).append('\n'));
            Files.createDirectories(GOLDEN.getParent());
            Files.writeString(GOLDEN, text.toString(), StandardCharsets.UTF_8);
        }
        Map<String, String> recorded = new LinkedHashMap<>();
        for (String line : Files.readAllLines(GOLDEN, StandardCharsets.UTF_8)) {
            int cut = line.lastIndexOf(' ');
            recorded.put(line.substring(0, cut), line.substring(cut + 1));
        }
        List<String> changed = new ArrayList<>();
        now.forEach((k, v) -> {
            if (!v.equals(recorded.get(k))) {
                changed.add(k + ": " + recorded.get(k) + " -> " + v);
            }
        });
        assertEquals(recorded.keySet(), now.keySet(), "the recorded renders and this test's differ");
        assertTrue(changed.isEmpty(), changed.size() + " renders changed pixels:\n" + String.join("\n", changed));
    }

    private String render(String command, String scene, String mode, List<String> flags) throws IOException {
        Path out = folder.resolve(scene.replace('.', '_') + "." + mode + ".png");
        List<String> args = new ArrayList<>(List.of(command, ProjectDir.resolve("scenes/" + scene).toString()));
        args.addAll(flags);
        args.addAll(List.of("-o", out.toString()));
        CliRun run = CliRun.of(args.toArray(String[]::new));
        assertEquals(0, run.code(), scene + " " + mode + ":\n" + run.err());
        return pixelHash(out);
    }

    /** SHA-256 of the image's size and decoded ARGB pixels, so that the PNG encoder's bytes do not matter. */
    static String pixelHash(Path png) throws IOException {
        BufferedImage image = ImageIO.read(png.toFile());
        int w = image.getWidth();
        int h = image.getHeight();
        ByteBuffer bytes = ByteBuffer.allocate(8 + 4 * w * h).putInt(w).putInt(h);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                bytes.putInt(image.getRGB(x, y));
            }
        }
        java.security.MessageDigest digest = Sha256.digest();
        digest.update(bytes.array());
        return Sha256.hex(digest);
    }

}
