package org.lass.gui;

import java.io.IOException;
import java.nio.file.Path;

import org.lass.image.ImageBuffer;

/**
 * What {@code lass preview}'s flags prepare before any window opens, for the command line's test
 * ({@code cli.MainTest}, which parses them into a {@link PreviewCommand}): {@link PreviewCommand#prepare}
 * and the scenes of the preview's tests are this package's.
 */
public final class PreparedPreviews {
    private PreparedPreviews() {
    }

    /**
     * The checked inputs of one preview.
     *
     * @param request the first render (null without a scene)
     * @param template the settings for scenes opened later
     * @param reference the reference image, or null
     */
    public record Prepared(PreviewRequest request, PreviewRequest template, ImageBuffer reference) {
    }

    /** {@link PreviewCommand#prepare} of an already parsed command: every flag checked, model and reference read. */
    public static Prepared of(PreviewCommand command) throws IOException {
        PreviewCommand.PreparedPreview prepared = command.prepare();
        return new Prepared(prepared.request(), prepared.template(), prepared.reference());
    }

    /** The preview tests' small scene of spheres ({@link GuiTestScenes#spheres}), written into {@code folder}. */
    public static Path spheres(Path folder, int width, int height, int aaMin, int aaMax) throws IOException {
        return GuiTestScenes.spheres(folder, width, height, aaMin, aaMax);
    }
}
