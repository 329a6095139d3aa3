package org.lass.flags;

import java.nio.file.Path;

import picocli.CommandLine.Option;

/** {@code --reference}: the image a render is compared with. A picocli mixin of {@code lass render} and {@code lass preview}. */
public final class ReferenceFlag {
    @Option(names = "--reference", paramLabel = "FILE",
        description = "Compare the render with this image (PNG) of the same size: RMSE, PSNR, largest pixel error,"
            + " visible errors (the preview's error view). With -anim, a # in its name is the frame number, as in"
            + " -o's. Default: none.")
    public Path reference;
}
