package org.lass.cli;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.concurrent.Callable;

import org.lass.gui.PreviewWindow;
import org.lass.sampling.LassSampler;
import org.lass.scene.TeeDisplay;
import org.sunflow.core.Display;

import org.lass.scene.CapturingDisplay;
import org.lass.scene.ImageFile;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.RenderStats;
import org.lass.scene.RenderSummary;
import org.lass.scene.Renderer;
import org.lass.scene.SceneLoader;
import org.lass.scene.SunflowLog;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;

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

    /** What a render produced: the scene, its pixels, its cost and the summary printed. */
    public record Result(LoadedScene scene, CapturingDisplay image, RenderStats stats, RenderSummary summary) {
    }

    @Override
    public Integer call() {
        Result result = execute();
        if (result != null) {
            io.out().print(result.summary().format());
        }
        return 0;
    }

    /** Renders as the flags say; returns null with {@code -buildonly}. */
    public Result execute() {
        SunflowLog.install().verbosity(flags.verbosity).stream(io.err())
                .progress(flags.progress || System.console() != null);
        LassSampler.register();
        LassRun lass = new LassRun(lassFlags);
        lass.validate(flags);
        RenderOptions options = flags.toRenderOptions().validate();
        ImageFile output = flags.output == null || flags.buildOnly ? null : ImageFile.create(flags.output);
        boolean done = false;
        try {
            LoadedScene scene = SceneLoader.load(flags.scene);
            scene.apply(options);
            if (flags.buildOnly) {
                io.out().println("built " + scene.file() + " (sha256 " + scene.contentHash() + ")");
                done = true;
                return null;
            }
            RenderOptions lassOptions = lass.prepare(scene, io.err());
            if (lassOptions != null) {
                scene.apply(lassOptions);
            }
            PreviewWindow window = null;
            if (lassFlags.preview) {
                PreviewWindow.requireDisplay();
                window = PreviewWindow.attach(scene.file().getFileName().toString(), lass.session(),
                    lass.referenceImage(), lassFlags.reference == null ? null : lassFlags.reference.toString());
            }
            Display forward = output == null ? null : output.display();
            if (window != null) {
                forward = forward == null ? window.display() : new TeeDisplay(forward, window.display());
            }
            CapturingDisplay display = new CapturingDisplay(forward);
            RenderStats stats;
            try {
                stats = Renderer.render(scene, display);
            } catch (RuntimeException e) {
                if (window != null) {
                    window.renderFailed(Main.oneLine(e.getMessage()));
                }
                throw e;
            }
            if (window != null) {
                window.renderFinished(stats);
            }
            RenderSummary summary = RenderSummary.of(scene, stats);
            lass.finish(display, stats, summary, io.out(), io.err());
            if (output != null) {
                output.commit();
                summary.add("output", output.target().toString());
            }
            done = true;
            if (window != null) {
                io.err().println("close the preview window to finish");
                window.awaitClosed();
            }
            return new Result(scene, display, stats, summary);
        } catch (IOException e) {
            throw new UncheckedIOException(e.getMessage(), e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return null;
        } finally {
            if (!done) {
                lass.abort();
            }
            if (output != null) {
                output.close();
            }
        }
    }
}
