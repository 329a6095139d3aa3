package org.lass.gui;

import java.nio.file.Path;
import java.util.Objects;

import org.lass.render.ImageSettings;
import org.lass.render.LabelSettings;
import org.lass.render.Outputs;
import org.lass.render.RenderJob;
import org.lass.render.TrainingSettings;

/**
 * One render the preview window runs: a {@link RenderJob}'s settings (image, policy, labels,
 * training) on a scene file or on the editor's text. {@link #job} is the job {@code lass render}
 * runs with the same settings; the preview writes nothing, so its outputs are none.
 *
 * @param scene the scene file, or null while none is chosen (such a request cannot be rendered)
 * @param policy the policy, as the window names it
 * @param image the image settings (the scene's own where null)
 * @param labels the label settings (the oracle's rule, a given model's or the learning's labels)
 * @param training how a render that learns trains
 * @param source the editor's text of the scene (rendered instead of the file), or null
 */
public record PreviewRequest(Path scene, PreviewChoice policy, ImageSettings image, LabelSettings labels,
        TrainingSettings training, SceneText source) {
    public PreviewRequest {
        Objects.requireNonNull(policy, "policy");
        Objects.requireNonNull(image, "image");
        Objects.requireNonNull(labels, "labels");
        Objects.requireNonNull(training, "training");
    }

    /**
     * A request for the scene file with the scene's settings but for these overrides (each null
     * for the scene's), the default labels and training.
     */
    public PreviewRequest(Path scene, PreviewChoice policy, int[] resolution, int[] antiAliasing, Integer threads) {
        this(scene, policy, overrides(resolution, antiAliasing, threads), LabelSettings.DEFAULT,
            TrainingSettings.DEFAULT, null);
    }

    /** The preview of {@code job}: its scene and settings (a preview writes nothing: its outputs are dropped). */
    public static PreviewRequest of(RenderJob job) {
        return new PreviewRequest(job.scene(), PreviewChoice.of(job.policy(), job.image().sampler()), job.image(),
            job.labels(), job.training(), null);
    }

    private static ImageSettings overrides(int[] resolution, int[] antiAliasing, Integer threads) {
        ImageSettings s = ImageSettings.SCENE.withThreads(threads);
        if (resolution != null) {
            s = s.withResolution(resolution[0], resolution[1]);
        }
        if (antiAliasing != null) {
            s = s.withAntiAliasing(antiAliasing[0], antiAliasing[1]);
        }
        return s;
    }

    /** The job this request renders, reading the scene from {@code file}. */
    public RenderJob job(Path file) {
        return new RenderJob(file, null, policy.image(image), policy.policy(), labels, training, Outputs.NONE);
    }

    /** The job this request renders from its scene file ({@code lass render}'s job with the same settings). */
    public RenderJob job() {
        if (scene == null) {
            throw new IllegalStateException("no scene file chosen");
        }
        return job(scene);
    }

    /** The same settings on another scene file. */
    public PreviewRequest withScene(Path other) {
        return new PreviewRequest(other, policy, image, labels, training, null);
    }

    /** The same settings on the editor's text (its file, when it has one, names it). */
    public PreviewRequest withSource(SceneText text) {
        return new PreviewRequest(text.file(), policy, image, labels, training, text);
    }

    /** The same scene and settings with another policy. */
    public PreviewRequest withPolicy(PreviewChoice other) {
        return new PreviewRequest(scene, other, image, labels, training, source);
    }

    /** Whether there is something to render. */
    public boolean hasScene() {
        return scene != null || source != null;
    }

    /** A short name of the scene for titles. */
    public String sceneName() {
        if (source != null) {
            return source.name();
        }
        return scene == null ? "untitled" : scene.getFileName().toString();
    }
}
