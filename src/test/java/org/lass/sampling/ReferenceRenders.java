package org.lass.sampling;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.lass.io.AtomicFile;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.ImageFile;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.Renderer;
import org.lass.scene.SceneLoader;
import org.lass.testkit.ProjectDir;

/**
 * The stock-Sunflow reference renders kept under {@code src/test/resources/reference/}: each small
 * scene rendered by Sunflow's own bucket sampler, uniform ({@code aa 2 2}) and adaptive
 * ({@code aa 0 2}, two contrasts), with the box and a wider filter, jitter on and off, 1 and 2
 * threads, at sizes that are not multiples of the bucket size. {@link #main} writes them.
 */
final class ReferenceRenders {
    /** One reference: scene, stock settings, and the lass settings that must reproduce it. */
    record Case(String scene, int width, int height, int stockMin, int stockMax, float contrast, String filter,
                boolean jitter, int threads, String policy, int lassMin) {
        String fileName() {
            return scene.replaceAll("\\.[a-z]+$", "") + "-" + width + "x" + height + "-aa" + stockMin + stockMax + "-c"
                + contrast + "-" + filter + (jitter ? "-jitter" : "") + "-t" + threads + ".png";
        }

        RenderOptions stockOptions() {
            return new RenderOptions().resolution(width, height).antiAliasing(stockMin, stockMax).contrast(contrast)
                .filter(filter).jitter(jitter).threads(threads).sampler("bucket");
        }

        RenderOptions lassOptions() {
            return new RenderOptions().resolution(width, height).antiAliasing(lassMin, stockMax).contrast(contrast)
                .filter(filter).jitter(jitter).threads(threads).sampler(LassSampler.NAME).parameter("lass.policy", policy);
        }
    }

    static final List<Case> CASES = List.of(
        new Case("edges.sc", 45, 37, 2, 2, 0.1f, "box", false, 1, "full", 2),
        new Case("edges.sc", 45, 37, 2, 2, 0.1f, "gaussian", false, 2, "full", 0),
        new Case("edges.sc", 45, 37, 0, 2, 0.1f, "gaussian", true, 2, "contrast", 0),
        new Case("glass.sc", 50, 35, 2, 2, 0.1f, "mitchell", true, 2, "full", 0),
        new Case("glass.sc", 50, 35, 0, 2, 0.05f, "gaussian", false, 1, "contrast", 0),
        new Case("textured_plane.sc", 40, 30, 0, 2, 0.1f, "box", false, 2, "contrast", 0),
        new Case("textured_plane.sc", 40, 30, 0, 2, 0.05f, "triangle", true, 2, "contrast", 0),
        new Case("textured_plane.sc", 40, 30, 2, 2, 0.1f, "triangle", true, 1, "full", 0),
        // The bench scene with an area light, glossy samples, fake GI, instanced boxes and two textures.
        new Case("interior.sc", 48, 27, 2, 2, 0.1f, "gaussian", false, 2, "full", 0),
        new Case("interior.sc", 48, 27, 0, 2, 0.1f, "gaussian", true, 2, "contrast", 0));

    private ReferenceRenders() {
    }

    static Path scenes() {
        return ProjectDir.resolve("scenes");
    }

    static Path folder() {
        return ProjectDir.resolve("src/test/resources/reference");
    }

    /** Renders every case with Sunflow's bucket sampler into the reference folder. */
    public static void main(String[] args) throws IOException {
        StringBuilder index = new StringBuilder("# Stock Sunflow renders (bucket sampler), written by ReferenceRenders\n");
        for (Case c : CASES) {
            LoadedScene scene = SceneLoader.load(scenes().resolve(c.scene()));
            scene.apply(c.stockOptions());
            Path target = folder().resolve(c.fileName());
            try (ImageFile file = ImageFile.create(target)) {
                Renderer.render(scene, new CapturingDisplay(file.display()));
                file.commit();
            }
            index.append(c).append('\n');
        }
        AtomicFile.writeString(folder().resolve("INDEX.txt"), index.toString(), "index");
    }
}
