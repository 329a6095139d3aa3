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
 * @param store the folder of models kept between renders ({@code --store}, {@link ModelStore}): read
 *     before a render that learns, written after it
 */
public record Outputs(Path image, Path heatmap, Path reference, Path savedModel, Path arff, Path store) {
    /** Nothing written. */
    public static final Outputs NONE = new Outputs(null, null, null, null, null, null);

    /** Outputs without a model store. */
    public Outputs(Path image, Path heatmap, Path reference, Path savedModel, Path arff) {
        this(image, heatmap, reference, savedModel, arff, null);
    }

    /** These outputs writing the image to {@code file}. */
    public Outputs withImage(Path file) {
        return new Outputs(file, heatmap, reference, savedModel, arff, store);
    }

    /** These outputs comparing with {@code file}. */
    public Outputs withReference(Path file) {
        return new Outputs(image, heatmap, file, savedModel, arff, store);
    }

    /** These outputs writing the heatmap to {@code file}. */
    public Outputs withHeatmap(Path file) {
        return new Outputs(image, file, reference, savedModel, arff, store);
    }

    /** These outputs keeping learned models in the store {@code folder} (null: none). */
    public Outputs withStore(Path folder) {
        return new Outputs(image, heatmap, reference, savedModel, arff, folder);
    }
}
