package org.lass.flags;

import java.nio.file.Path;

import org.lass.learning.LearnPatches;

import picocli.CommandLine.Option;

/**
 * How a render decides which nodes to refine, at most one of four ways: a built-in policy, a
 * training pass, a model, or learning inside the render. An exclusive argument group, shared by
 * {@code lass render} (and {@code lass spark}'s render flags) and {@code lass preview}; declare it
 * as {@code @ArgGroup(exclusive = true, multiplicity = "0..1") PolicyFlags policy = new PolicyFlags();}.
 */
public final class PolicyFlags {
    @Option(names = "--policy", paramLabel = "NAME", converter = Converters.Policy.class,
        description = "Render with lass's sampler and this refine policy: full, contrast or oracle; the preview also "
            + "takes ipr (Sunflow's progressive sampler, render's -ipr). Default: Sunflow's own sampler (or -sampler);"
            + " " + PolicyName.PREVIEW_DEFAULT_NAME + " in the preview.")
    public PolicyName policy;

    @Option(names = "--train", paramLabel = "MODEL",
        description = "Render at full depth, stream one instance per node into ARFF, train a classifier and write "
            + "MODEL (with its report MODEL.json). The preview shows that pass (the full policy) and trains nothing.")
    public Path train;

    @Option(names = "--adaptive", paramLabel = "MODEL",
        description = "Render with the learned policy of a lass model file (render also reads a Weka Explorer model"
            + " with --arff's header).")
    public Path adaptive;

    @Option(names = "--learn",
        description = "Learn inside the render: " + LearnPatches.SIDE + "x" + LearnPatches.SIDE + "-pixel patches spread"
            + " over the image at full depth, a"
            + " fixed-parameter model trained on their nodes in memory, then every bucket with it (the preview"
            + " shows the two phases with render's defaults).")
    public boolean learn;
}
