package org.lass.cli;

import java.util.concurrent.Callable;
import java.util.function.Consumer;

import org.lass.gui.PreviewWindow;
import org.lass.image.ImageBuffer;
import org.lass.render.Io;
import org.lass.render.RenderJob;
import org.lass.render.RenderResult;
import org.lass.render.Rendered;
import org.lass.render.ResultJson;
import org.lass.render.UsageException;
import org.lass.sampling.RenderSession;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderStats;
import org.sunflow.core.Display;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code lass render SCENE [flags]}: renders a scene as Sunflow's command line would and prints
 * a summary (resolution, sampler, samples per pixel, rays, wall time) to standard output.
 */
@Command(name = "render", mixinStandardHelpOptions = true, separator = " ", sortOptions = false,
        description = "Render a Sunflow scene and print a summary of what it cost.")
public final class RenderCommand implements Callable<Integer> {
    @Mixin
    RenderFlags flags = new RenderFlags();

    @Mixin
    LassFlags lassFlags = new LassFlags();

    private final Io io;

    public RenderCommand(Io io) {
        this.io = io;
    }

    @Option(names = "--json", description = "Print the result as JSON instead of the text summary: one object on one"
            + " line per frame, on standard output.")
    boolean json;

    /** Sees every result {@link #call} prints (null: none), for in-process callers of the command line. */
    private Consumer<RenderResult> printed;

    /** Hands every result {@link #call} prints to {@code consumer} too. */
    RenderCommand onPrinted(Consumer<RenderResult> consumer) {
        this.printed = consumer;
        return this;
    }

    /** The job these flags ask for: the front end's one translation. */
    RenderJob job() {
        return lassFlags.toJob(flags);
    }

    @Override
    public Integer call() {
        job().render(io, lassFlags.preview ? RenderCommand::preview : null, this::print, false);
        return 0;
    }

    /** The text summary, or with {@code --json} the same result as one line of JSON. */
    private void print(Rendered result) {
        io.out().print(json ? ResultJson.write(result.render()) + System.lineSeparator() : result.summary().format());
        if (printed != null) {
            printed.accept(result.render());
        }
    }

    /** Renders one frame as the flags say; null with {@code -buildonly}. */
    public Rendered execute() {
        if (flags.anim != null) {
            throw new UsageException("-anim renders several frames: use RenderJob.render");
        }
        return job().renderOne(io);
    }

    /**
     * The render flags of {@code lass spark}, as {@code lass render} parses them: mixins of the spark
     * command's line ({@link Main}), read once it is parsed.
     */
    @Command(name = "lass spark")
    static final class SparkFlags {
        @Mixin
        RenderFlags render = new RenderFlags();

        @Mixin
        LassFlags lass = new LassFlags();

        /** The job these flags ask for; a flag a distributed render cannot take is a {@link UsageException}. */
        RenderJob job() {
            if (lass.preview) {
                throw new UsageException("lass spark does not take --train, --heatmap, --reference, --preview,"
                    + " -buildonly, -ipr, -showaa (render locally for those)");
            }
            return lass.toJob(render);
        }
    }

    /** {@code --preview}: the render in a live window. */
    private static RenderJob.View preview(LoadedScene scene, RenderSession session, ImageBuffer reference,
                                          String referenceName) {
        PreviewWindow.requireDisplay();
        PreviewWindow window = PreviewWindow.attach(scene.file().getFileName().toString(), session, reference,
            referenceName);
        return new RenderJob.View() {
            @Override
            public Display display() {
                return window.display();
            }

            @Override
            public void renderFailed(String message) {
                window.renderFailed(message);
            }

            @Override
            public void renderFinished(RenderStats stats) {
                window.renderFinished(stats);
            }

            @Override
            public void awaitClosed() throws InterruptedException {
                window.awaitClosed();
            }
        };
    }
}
