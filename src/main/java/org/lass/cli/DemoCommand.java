package org.lass.cli;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.concurrent.Callable;

import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code lass demo}: renders the gumbo-and-teapot scene into {@code out/demo/} and writes the
 * printed summary beside the image. Paths are relative to the lass folder (system property
 * {@code lass.home}, set by the launcher; the working folder otherwise).
 */
@Command(name = "demo", mixinStandardHelpOptions = true, separator = " ",
        description = "Render the demo scene into out/demo/ and write its summary.")
public final class DemoCommand implements Callable<Integer> {
    /** The demo scene, relative to the lass folder. */
    static final String SCENE = "scenes/gumbo_teapot.sc";

    @Option(names = "-v", paramLabel = "LEVEL", defaultValue = "2",
            description = "Sunflow log verbosity 0..4. Default: ${DEFAULT-VALUE}.")
    int verbosity;

    @Option(names = "-threads", paramLabel = "N", defaultValue = "0",
            description = "Render threads, 0 for one per core. Default: ${DEFAULT-VALUE}.")
    int threads;

    private final Io io;

    public DemoCommand(Io io) {
        this.io = io;
    }

    static Path home() {
        return Path.of(System.getProperty("lass.home", ".")).toAbsolutePath().normalize();
    }

    @Override
    public Integer call() throws IOException {
        Path home = home();
        Path outFolder = home.resolve("out/demo");
        Files.createDirectories(outFolder);
        Path image = outFolder.resolve("gumbo_teapot.png");
        RenderCommand render = new RenderCommand(io);
        new CommandLine(render).parseArgs(home.resolve(SCENE).toString(),
                "-resolution", "400", "225", "-aa", "0", "2", "-threads", Integer.toString(threads),
                "-v", Integer.toString(verbosity), "-o", image.toString());
        RenderCommand.Result result = render.execute();
        String summary = result.summary().format();
        writeAtomically(outFolder.resolve("summary.txt"), summary);
        io.out().print(summary);
        io.out().println("wrote " + image + " and " + outFolder.resolve("summary.txt"));
        return 0;
    }

    static void writeAtomically(Path target, String text) throws IOException {
        Path temporary = Files.createTempFile(target.toAbsolutePath().getParent(), "." + target.getFileName(), ".tmp");
        try {
            Files.writeString(temporary, text, StandardCharsets.UTF_8);
            try {
                Files.move(temporary, target, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(temporary, target, StandardCopyOption.REPLACE_EXISTING);
            }
        } finally {
            Files.deleteIfExists(temporary);
        }
    }
}
