package org.lass.flags;

import org.lass.features.LabelKind;
import org.lass.training.RenderDefaults;

import picocli.CommandLine.Option;

/**
 * How nodes are labelled: the label's kind and its threshold T, for the oracle and for training. A
 * picocli mixin of {@code lass render} and {@code lass preview}; unset values are null, the mode's
 * default ({@link RenderDefaults}) filled in by whoever reads them.
 */
public final class LabelFlags {
    @Option(names = "--threshold", paramLabel = "T",
        description = "Label threshold: the oracle's, and the training label's (summed RGB change). Default: "
            + RenderDefaults.THRESHOLD + " (" + RenderDefaults.LEARN_THRESHOLD + " with --learn).")
    public Double threshold;

    @Option(names = "--label", paramLabel = "KIND", converter = Converters.Label.class,
        description = "Label: mean (the paper's: change of the node's mean colour) or mse (mean squared change "
            + "of its fill). Default: " + RenderDefaults.LABEL_NAME + ".")
    public LabelKind label;

    /** The label kind asked for, else the default ({@link RenderDefaults#LABEL}). */
    public LabelKind labelOrDefault() {
        return label == null ? RenderDefaults.LABEL : label;
    }
}
