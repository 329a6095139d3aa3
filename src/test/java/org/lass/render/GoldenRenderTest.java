package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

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
import org.lass.sampling.Policies;
import org.lass.spark.SparkRuns;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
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
    static final ImageSettings SMALL = Jobs.image(64, 36, 0, 2).withThreads(2);
    static final ImageSettings LEARN_SIZE = Jobs.image(128, 72, 0, 2).withThreads(2);

    /** One way of rendering: the image settings and the policy. */
    record Mode(ImageSettings image, PolicyChoice policy) {
    }

    @TempDir
    Path folder;

    /** Mode name to its settings. */
    static Map<String, Mode> modes() {
        Path model = ProjectDir.resolve(MODEL);
        Map<String, Mode> m = new LinkedHashMap<>();
        m.put("sunflow", new Mode(SMALL.withSampler("bucket"), new PolicyChoice.Stock()));
        m.put("contrast", new Mode(SMALL, Jobs.policy(Policies.CONTRAST)));
        m.put("full", new Mode(SMALL, Jobs.policy(Policies.FULL)));
        m.put("oracle", new Mode(SMALL, Jobs.policy(Policies.ORACLE)));
        m.put("adaptive", new Mode(SMALL, new PolicyChoice.Learned(model, null, null)));
        m.put("learn", new Mode(LEARN_SIZE, new PolicyChoice.Learn(null, 0.2, null)));
        return m;
    }

    @Test
    void everyShippedSceneRendersTheRecordedPixels() throws IOException {
        Map<String, String> now = new LinkedHashMap<>();
        for (String scene : SCENES) {
            for (Map.Entry<String, Mode> mode : modes().entrySet()) {
                now.put(scene + " " + mode.getKey(), render(false, scene, mode.getKey(), mode.getValue()));
            }
        }
        // Spark in local mode: one job per scene costs seconds, so three scenes of different kinds.
        for (String scene : List.of("gumbo_teapot.sc", "include_textured.sc", "spheres.java")) {
            now.put(scene + " spark-adaptive", render(true, scene, "spark-adaptive", new Mode(SMALL,
                new PolicyChoice.Learned(ProjectDir.resolve(MODEL), null, null))));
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

    /** Renders {@code scene} in {@code mode}, locally or on Spark in local mode; the hash of its image's pixels. */
    private String render(boolean onSpark, String scene, String mode, Mode settings) throws IOException {
        Path out = folder.resolve(scene.replace('.', '_') + "." + mode + ".png");
        RenderJob job = Jobs.of(scene).withImage(settings.image()).withPolicy(settings.policy())
            .withOutputs(Jobs.writing(out));
        JobRun run = onSpark ? SparkRuns.run(job, "local[2]") : JobRun.of(job);
        assertEquals(1, run.results().size(), scene + " " + mode + ":\n" + run.err());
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
