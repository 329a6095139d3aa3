package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.bench.EqualPsnr;
import org.lass.image.ImageIo;
import org.lass.render.ImageSettings;
import org.lass.render.Io;
import org.lass.render.RenderJob;
import org.lass.testkit.Jobs;
import picocli.CommandLine;

/**
 * The demo on a small image: two turntable frames at 64x36, rendered once for the class. Its typed
 * figures must be what the yardstick says (each frame's lass PSNR bracketed on its replayed sweep, the
 * rule's samples interpolated there, the real renders equal to the replays) and its table must print
 * exactly those figures.
 */
class DemoRunTest {
    @TempDir
    static Path out;
    static DemoRun.Result result;
    static String log;

    @BeforeAll
    static void renderTheDemoSmall() throws Exception {
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        Io io = new Io(new PrintStream(PrintStream.nullOutputStream()), new PrintStream(err, true, StandardCharsets.UTF_8));
        ImageSettings image = Jobs.image(64, 36, 0, 2).withThreads(2);
        DemoRun.Spec spec = DemoRun.Spec.animation(Jobs.scene("turntable.java"), new RenderJob.Frames(1, 2), image,
            DemoCommand.CONTRASTS, out);
        result = new DemoRun(spec, io).run();
        log = err.toString(StandardCharsets.UTF_8);
        System.out.println(DemoTable.of(result));
    }

    @Test
    void everyFrameIsRenderedAndWritten() throws Exception {
        assertEquals(List.of(1, 2), result.frames().stream().map(f -> f.shot().frame()).toList(), log);
        for (int f = 1; f <= 2; f++) {
            for (String name : new String[] {"reference", "learned"}) {
                Path file = out.resolve(String.format(Locale.ROOT, "%s.%04d.png", name, f));
                assertTrue(Files.isRegularFile(file), file + "\n" + log);
                assertEquals(64, ImageIo.readImage(file).getWidth());
            }
        }
        // Frame 1 pays for the learning (or falls back); a later frame never learns a model of its own.
        assertTrue(result.frames().get(1).learning() != DemoRun.Learning.LEARNED, result.frames().get(1).toString());
    }

    @Test
    void theRulesRealRendersTraceWhatItsReplaysSaid() {
        assertTrue(result.replayMismatches().isEmpty(), result.replayMismatches().toString());
        for (DemoRun.Frame f : result.frames()) {
            if (f.bracket() != null) {
                assertNotNull(f.ruleLow());
                assertEquals(f.bracket().low().samplesPerPixel(), f.ruleLow().samplesPerPixel(), 0);
                assertEquals(f.bracket().high().psnr(), f.ruleHigh().psnr(), 0);
            }
        }
    }

    @Test
    void eachFramesSweepIsTheRulesAndBracketsLassWhereItCan() {
        for (DemoRun.Frame f : result.frames()) {
            assertEquals(DemoCommand.CONTRASTS, f.sweep().stream().map(EqualPsnr.Point::contrast).toList());
            // Full depth takes at least as many samples as the tightest contrast, the loosest fewest of all.
            double loosest = f.sweep().get(0).samplesPerPixel();
            assertTrue(f.sweep().stream().allMatch(p -> p.samplesPerPixel() >= loosest), f.sweep().toString());
            assertTrue(f.reference().samplesPerPixel() >= f.sweep().get(f.sweep().size() - 1).samplesPerPixel());
            EqualPsnr.Bracket b = f.bracket();
            assertEquals(EqualPsnr.at(f.sweep(), f.lass().psnr()).orElse(null), b);
            if (b != null) {
                assertTrue(b.low().psnr() <= f.lass().psnr() && f.lass().psnr() <= b.high().psnr(), f.toString());
                assertTrue(f.ruleSamples() >= b.low().samplesPerPixel() && f.ruleSamples() <= b.high().samplesPerPixel());
                double lo = Math.min(f.ruleLow().seconds(), f.ruleHigh().seconds());
                double hi = Math.max(f.ruleLow().seconds(), f.ruleHigh().seconds());
                assertTrue(f.ruleSeconds() >= lo - 1e-12 && f.ruleSeconds() <= hi + 1e-12, f.toString());
            }
        }
        assertTrue(result.wallSeconds() > result.lassSeconds(), "the demo's time includes every render");
    }

    @Test
    void theTablePrintsTheResultsOwnFigures() {
        String table = DemoTable.of(result);
        for (DemoRun.Frame f : result.frames()) {
            assertTrue(table.contains(String.format(Locale.ROOT, "%.2f", f.lass().psnr())), table);
            assertTrue(table.contains(String.format(Locale.ROOT, "%.3f", f.lass().samplesPerPixel())), table);
            assertTrue(table.contains(f.learning().words), table);
        }
        assertTrue(table.contains(String.format(Locale.ROOT, "%.3f", result.lassSamples() / 2)), table);
        if (result.allBracketed()) {
            assertEquals(result.lassSamples() / result.ruleSamples(), result.samplesRatio(), 1e-12);
            assertTrue(table.contains(String.format(Locale.ROOT, "%.3fx its samples, %.3fx its time",
                result.samplesRatio(), result.timeRatio())), table);
            DemoRun.Frame first = result.frames().get(0);
            DemoRun.Frame second = result.frames().get(1);
            assertTrue(table.contains(String.format(Locale.ROOT, "frame 1 alone (%s): %.3fx the samples",
                first.learning().words, first.lass().samplesPerPixel() / first.ruleSamples())), table);
            assertTrue(table.contains(String.format(Locale.ROOT, "frames 2-2: %.3fx, %.3fx.",
                second.lass().samplesPerPixel() / second.ruleSamples(), second.lass().seconds() / second.ruleSeconds())),
                table);
        } else {
            assertTrue(table.contains("no whole-run figure at equal PSNR"), table);
        }
        assertFalse(table.contains("NOT equal"), table);
    }

    @Test
    void viewsOfOneSetShareTheStoredModel(@TempDir Path views) throws Exception {
        Path stale = views.resolve("store/stale.model");
        Files.createDirectories(stale.getParent());
        Files.writeString(stale, "an earlier demo's entry");
        DemoRun.Spec spec = DemoRun.Spec.views(List.of(Jobs.scene("gumbo_teapot.sc"), Jobs.scene("gumbo_view_side.sc")),
            Jobs.image(48, 27, 0, 2).withThreads(2), DemoCommand.CONTRASTS, views);
        DemoRun.Result r = new DemoRun(spec, new Io(new PrintStream(PrintStream.nullOutputStream()),
            new PrintStream(PrintStream.nullOutputStream()))).run();
        assertEquals(List.of("gumbo_teapot", "gumbo_view_side"), r.frames().stream().map(f -> f.shot().label()).toList());
        assertFalse(Files.exists(stale), "the store starts empty");
        for (DemoRun.Frame f : r.frames()) {
            assertTrue(Files.isRegularFile(views.resolve("learned." + f.shot().label() + ".png")));
            assertTrue(Files.isRegularFile(views.resolve("reference." + f.shot().label() + ".png")));
        }
        // Only the first view may learn a model; the second takes it from the store (or renders the rule).
        assertTrue(r.frames().get(1).learning() != DemoRun.Learning.LEARNED, r.frames().get(1).toString());
        assertTrue(r.replayMismatches().isEmpty(), r.replayMismatches().toString());
        assertTrue(DemoTable.of(r).contains("(one model, --store)"));
    }

    @Test
    void theDemosFlagsBecomeItsSpec() {
        DemoCommand demo = new DemoCommand(new Io(System.out, System.err));
        new CommandLine(demo).parseArgs("-resolution", "80", "45", "-threads", "1", "-v", "2", "-anim", "3", "4");
        DemoRun.Spec spec = demo.spec();
        assertEquals(80, (int) spec.image().width());
        assertEquals(45, (int) spec.image().height());
        assertEquals(1, (int) spec.image().threads());
        assertEquals(2, spec.image().verbosity());
        assertEquals(new RenderJob.Frames(3, 4), spec.frames());
        assertEquals(List.of("0003", "0004"), spec.shots().stream().map(DemoRun.Shot::label).toList());
        assertTrue(spec.scene().endsWith(DemoCommand.SCENE), spec.scene().toString());
        DemoRun.Spec defaults = new DemoCommand(new Io(System.out, System.err)).spec();
        assertEquals(DemoCommand.WIDTH, (int) defaults.image().width());
        assertEquals(new RenderJob.Frames(DemoCommand.FIRST_FRAME, DemoCommand.LAST_FRAME), defaults.frames());
    }
}
