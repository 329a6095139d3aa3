package org.lass.render;

import java.nio.file.Path;

/**
 * What a render writes besides its summary, each null for none.
 *
 * @param image the image ({@code .png}, {@code .hdr}, ...); with several frames a {@code #} in the
 *     file name becomes the frame number
 * @param heatmap primary samples per pixel as a colour-mapped PNG
 * @param reference the image to compare with (read, not written; a {@code #} as in {@code image})
 * @param savedModel the model a render that learns (or matches) trained
 * @param arff where a training render keeps its instances (else a temporary file)
 */
public record Outputs(Path image, Path heatmap, Path reference, Path savedModel, Path arff) {
    /** Nothing written. */
    public static final Outputs NONE = new Outputs(null, null, null, null, null);

    /** These outputs writing the image to {@code file}. */
    public Outputs withImage(Path file) {
        return new Outputs(file, heatmap, reference, savedModel, arff);
    }

    /** These outputs comparing with {@code file}. */
    public Outputs withReference(Path file) {
        return new Outputs(image, heatmap, file, savedModel, arff);
    }

    /** These outputs writing the heatmap to {@code file}. */
    public Outputs withHeatmap(Path file) {
        return new Outputs(image, file, reference, savedModel, arff);
    }
}
