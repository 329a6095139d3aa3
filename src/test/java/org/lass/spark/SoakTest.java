package org.lass.spark;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.PrintStream;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.FutureTask;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import org.jfree.chart.ChartFactory;
import org.jfree.chart.JFreeChart;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.lass.render.BucketRender;
import org.lass.render.Io;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.sampling.Policies;
import org.lass.testkit.Jobs;
import org.lass.gui.PreviewChoice;
import org.lass.gui.PreviewModel;
import org.lass.gui.PreviewRenderer;
import org.lass.gui.PreviewRequest;
import org.lass.io.AtomicFile;
import org.lass.model.ModelFile;

/**
 * Soak: hundreds of small renders in one JVM through the in-process paths the preview window and
 * Spark executors use (one {@link PreviewRenderer} for every preview render, as the window keeps
 * one; {@link RenderTiles#call}, the executor's function, for the executor renders), cycling
 * through a learned model, {@code --learn}, the contrast rule and Sunflow's ipr sampler. After a
 * full GC, the heap in use, the live threads and the open file descriptors ({@code /proc/self/fd})
 * must stay within fixed bounds of their values after the first 20 renders. Then a long {@code -anim}
 * of 240 tiny frames as a typed job in this JVM (each frame handed on and dropped, as the command
 * line does), sampled while it runs: its heap after GC
 * must not grow with the frames. The figures go to {@code target/soak/} (CSV and a PNG plot).
 */
@Timeout(value = 240, unit = TimeUnit.SECONDS)
class SoakTest {
    static final int RENDERS = 200;
    static final int WARM_UP = 20;
    static final long HEAP_BOUND = 24L << 20;
    static final long ANIM_HEAP_BOUND = 1L << 20;
    static final int THREAD_BOUND = 4;
    static final int FD_BOUND = 8;
    static final Path OUT = SparkRenderTest.PROJECT.resolve("target/soak");

    @TempDir
    Path folder;

    record Sample(int renders, long heap, int threads, long fds) {
    }

    static Sample sample(int renders) throws IOException {
        for (int i = 0; i < 3; i++) {
            System.gc();
        }
        long heap = ManagementFactory.getMemoryMXBean().getHeapMemoryUsage().getUsed();
        int threads = ManagementFactory.getThreadMXBean().getThreadCount();
        long fds;
        try (Stream<Path> s = Files.list(Path.of("/proc/self/fd"))) {
            fds = s.count();
        }
        return new Sample(renders, heap, threads, fds);
    }

    @Test
    void manyRendersInOneJvmKeepHeapThreadsAndDescriptorsBounded() throws Exception {
        // A scene that loads in a millisecond, so that the renders, not the loading, are what repeats.
        String scene = Files.writeString(folder.resolve("balls.sc"), """
            image { resolution 64 48 aa 0 2 filter gaussian }
            camera { type pinhole eye 0 -5 1.5 target 0 0 0.5 up 0 0 1 fov 45 aspect 1.333 }
            shader { name warm type diffuse diff 0.9 0.5 0.2 }
            shader { name cold type shiny diff 0.1 0.3 0.7 refl 0.4 }
            shader { name ground type diffuse diff 0.6 0.6 0.6 }
            object { shader warm type sphere c -0.6 0 0.6 r 0.6 }
            object { shader cold type sphere c 0.7 0.4 0.4 r 0.4 }
            object { shader ground type plane p 0 0 0 n 0 0 1 }
            light { type point color { "sRGB nonlinear" 1 1 1 } power 100 p 1 -3 5 }
            """).toString();
        // A stored model of the same depth and features (the model's features are per node level, not per scene).
        Path modelPath = SparkRenderTest.MODEL;
        ModelFile model = ModelFile.load(modelPath);
        RenderJob common = RenderJob.of(Path.of(scene)).withImage(Jobs.quiet().withResolution(32, 24).withBucket(16, "row"));
        RenderJob adaptiveJob = common.withPolicy(new PolicyChoice.Learned(modelPath, null, null));
        RenderJob contrastJob = common.withPolicy(Jobs.policy(Policies.CONTRAST));
        BucketRender adaptiveRender = BucketRender.of(adaptiveJob);
        BucketRender.Plan plan = adaptiveRender.plan(new PrintStream(PrintStream.nullOutputStream()), 1);
        String dir = Path.of(scene).toAbsolutePath().getParent().toString();
        RenderTiles adaptive = new RenderTiles(adaptiveRender.taskJob(), null, null, scene, modelPath.toString(), dir, plan.bucketsX(),
            plan.bucketsY(), 0, BucketRender.Stage.RENDER, 0, 1, 0, 0);
        RenderTiles contrast = new RenderTiles(BucketRender.of(contrastJob).taskJob(), null, null, scene, null, dir, plan.bucketsX(), plan.bucketsY(),
            0, BucketRender.Stage.RENDER, 0, 1, 0, 0);
        TileTask all = TileTask.split(plan.buckets(), 1).get(0);
        List<PreviewChoice> previews = List.of(PreviewChoice.learned(modelPath, 0.5), PreviewChoice.learn(),
            PreviewChoice.named("contrast"), PreviewChoice.ipr());

        PreviewModel previewModel = new PreviewModel();
        PreviewRenderer preview = new PreviewRenderer(previewModel);
        List<Sample> samples = new ArrayList<>();
        try {
            long[] nanos = new long[6];
            for (int i = 1; i <= RENDERS; i++) {
                long t0 = System.nanoTime();
                // learned, --learn (every other round: it trains, the dearest), contrast, ipr, executor adaptive, executor contrast
                int kind = i % 6 == 1 && i % 12 == 7 ? 2 : i % 6;
                if (kind < 4) {
                    preview.start(new PreviewRequest(Path.of(scene), previews.get(kind), kind == 1 ? new int[] {64, 48} : new int[] {32, 24},
                        new int[] {0, 2}, 2));
                    assertTrue(preview.awaitIdle(60_000), "preview render " + i + " did not end");
                    assertEquals(PreviewModel.RenderState.DONE, previewModel.state(), i + ": " + previewModel.statusText());
                } else {
                    TileResult r = (kind == 4 ? adaptive : contrast).call(all);
                    assertNull(r.error(), r.error());
                    assertEquals(plan.buckets(), r.tiles().size());
                }
                nanos[kind] += System.nanoTime() - t0;
                if (i == WARM_UP || i % 20 == 0 && i > WARM_UP) {
                    samples.add(sample(i));
                }
            }
            System.out.println("soak seconds per kind: " + java.util.Arrays.toString(java.util.Arrays.stream(nanos)
                .mapToObj(n -> String.format(Locale.ROOT, "%.2f", n / 1e9)).toArray()));
        } finally {
            preview.shutdown();
        }
        Sample base = samples.get(0);
        write("soak", samples);
        for (Sample s : samples) {
            assertTrue(s.heap() - base.heap() <= HEAP_BOUND, String.format(Locale.ROOT,
                "heap after GC grew by %.1f MB after %d renders: %s", (s.heap() - base.heap()) / 1048576.0, s.renders(), samples));
            assertTrue(s.threads() - base.threads() <= THREAD_BOUND, "threads grew: " + samples);
            assertTrue(s.fds() - base.fds() <= FD_BOUND, "file descriptors grew: " + samples);
        }
    }

    @Test
    void aLongAnimationRunsInBoundedMemory() throws Exception {
        int frames = 240;
        Path pattern = folder.resolve("f.#.png");
        List<Sample> samples = new ArrayList<>();
        // The frames rendered, or what the render threw, are kept by the task and checked on the test thread after the
        // join (an assertion failing in the render thread would end only that thread, not the test). The frames go to
        // a counter only, as the command line prints and drops them: nothing keeps them.
        RenderJob job = RenderJob.of(SparkRenderTest.SCENE).withFrames(new RenderJob.Frames(0, frames - 1))
            .withImage(Jobs.image(16, 12, 0, 0).withThreads(1)).withOutputs(Jobs.writing(pattern));
        PrintStream nowhere = new PrintStream(PrintStream.nullOutputStream());
        FutureTask<Integer> animation = new FutureTask<>(() -> {
            int[] rendered = {0};
            job.render(new Io(nowhere, nowhere), null, frame -> rendered[0]++, false);
            return rendered[0];
        });
        Thread render = new Thread(animation, "soak-animation");
        render.start();
        // A sample every 20 frames written (a warm JVM writes 240 tiny frames in a few seconds).
        int next = WARM_UP;
        while (render.isAlive()) {
            render.join(5);
            int done;
            try (Stream<Path> s = Files.list(folder)) {
                done = (int) s.filter(p -> p.getFileName().toString().endsWith(".png")).count();
            }
            if (done >= next) {
                samples.add(sample(done));
                next = done + 20;
            }
        }
        assertEquals(frames, framesRendered(animation), "frames the -anim render finished");
        assertEquals(frames, Files.list(folder).filter(p -> p.getFileName().toString().endsWith(".png")).count());
        write("anim", samples);
        List<Sample> early = samples.stream().filter(s -> s.renders() >= WARM_UP && s.renders() <= frames / 3).toList();
        List<Sample> late = samples.stream().filter(s -> s.renders() > 2 * frames / 3).toList();
        assertTrue(!early.isEmpty() && !late.isEmpty(), "too few samples: " + samples);
        // The samples are taken while the render thread runs, so one may catch a frame's own working set in
        // flight (seen: 23 MB once in 12 samples). What a leak raises is the floor: the least heap of a stretch.
        long earlyFloor = early.stream().mapToLong(Sample::heap).min().orElseThrow();
        long lateFloor = late.stream().mapToLong(Sample::heap).min().orElseThrow();
        // Kept frames would cost about 40 kB each here (the image and the summary): 80 frames, 3 MB.
        assertTrue(lateFloor - earlyFloor <= ANIM_HEAP_BOUND, String.format(Locale.ROOT,
            "heap after GC grew by %.1f MB from frames %d..%d to the last third: %s", (lateFloor - earlyFloor) / 1048576.0,
            WARM_UP, frames / 3, samples));
    }

    /** The finished task's value; what its thread threw is thrown again here, on the test thread. */
    private static int framesRendered(FutureTask<Integer> task) throws Exception {
        try {
            return task.get();
        } catch (ExecutionException e) {
            if (e.getCause() instanceof Error error) {
                throw error;
            }
            if (e.getCause() instanceof Exception thrown) {
                throw thrown;
            }
            throw e;
        }
    }

    private static void write(String name, List<Sample> samples) throws IOException {
        Files.createDirectories(OUT);
        StringBuilder csv = new StringBuilder("renders,heap_mb,threads,fds\n");
        XYSeries heap = new XYSeries("heap after GC (MB)");
        XYSeries threads = new XYSeries("live threads");
        XYSeries fds = new XYSeries("open file descriptors");
        for (Sample s : samples) {
            csv.append(String.format(Locale.ROOT, "%d,%.2f,%d,%d%n", s.renders(), s.heap() / 1048576.0, s.threads(), s.fds()));
            heap.add(s.renders(), s.heap() / 1048576.0);
            threads.add(s.renders(), s.threads());
            fds.add(s.renders(), s.fds());
        }
        AtomicFile.writeString(OUT.resolve(name + ".csv"), csv.toString(), "soak figures");
        XYSeriesCollection data = new XYSeriesCollection();
        data.addSeries(heap);
        data.addSeries(threads);
        data.addSeries(fds);
        JFreeChart chart = ChartFactory.createXYLineChart(name.equals("soak")
                ? "Soak: renders in one JVM (preview and executor paths)" : "Long -anim: frames in one JVM",
            name.equals("soak") ? "renders" : "frames written", "value", data);
        java.awt.image.BufferedImage image = chart.createBufferedImage(720, 400);
        AtomicFile.write(OUT.resolve(name + ".png"), "soak plot", out -> javax.imageio.ImageIO.write(image, "png", out));
    }

}
