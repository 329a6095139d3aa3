package org.lass.fuzz;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.Random;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import javax.imageio.ImageIO;

import net.jqwik.api.lifecycle.AroundPropertyHook;
import net.jqwik.api.lifecycle.PropertyExecutionResult;
import net.jqwik.api.lifecycle.PropertyExecutor;
import net.jqwik.api.lifecycle.PropertyLifecycleContext;
import org.lass.render.RenderJob;
import org.lass.testkit.Failure;
import org.lass.testkit.ProjectDir;

/**
 * What the fuzz suites share: the mutations, a run of the typed call under test (a render job, the
 * trainer) in-process with the process's own standard streams captured, with a time limit, and the
 * oracle every case must pass: it returns with the expected output written, or it throws what the
 * command line reports as one {@code lass: error:} line with exit 1 or 2 ({@link Failure}: that
 * mapping is {@code cli.MainTest}'s), prints nothing else and leaves no output file; never a stack
 * trace, a hang past the limit or a partial or temporary file.
 */
final class Fuzz {
    static final Path PROJECT = ProjectDir.path().toAbsolutePath().normalize();
    /** Seconds one case may take (a tiny render takes well under one). */
    static final long LIMIT_SECONDS = Long.getLong("lass.fuzz.limit", 30);
    /** Failing inputs are kept here so that a case can be rerun by hand. */
    static final Path FAILURES = PROJECT.resolve("target/fuzz-failures");

    private static final ExecutorService RUNNER = Executors.newCachedThreadPool(r -> {
        Thread t = new Thread(r, "fuzz-case");
        t.setDaemon(true);
        return t;
    });

    private Fuzz() {
    }

    /** Reads {@code lass.fuzz.tries} (and {@code lass.fuzz.seed}) so that a long run needs no code change. */
    public static final class Tries implements AroundPropertyHook {
        /** Registered on a test class, the hook reaches its properties only when it propagates to them. */
        @Override
        public net.jqwik.api.lifecycle.PropagationMode propagateTo() {
            return net.jqwik.api.lifecycle.PropagationMode.ALL_DESCENDANTS;
        }

        @Override
        public PropertyExecutionResult aroundProperty(PropertyLifecycleContext context, PropertyExecutor property) {
            String tries = System.getProperty("lass.fuzz.tries");
            if (tries != null && !tries.isBlank()) {
                context.attributes().setTries(Integer.parseInt(tries.trim()));
            }
            String seed = System.getProperty("lass.fuzz.seed");
            if (seed != null && !seed.isBlank()) {
                context.attributes().setSeed(seed.trim());
            }
            return property.execute();
        }
    }

    // ------------------------------------------------------------------ mutations

    /** Values a number is replaced with: huge, negative, zero, tiny, not finite. */
    static final String[] ODD_NUMBERS = {"1e30", "-1e30", "2147483647", "-2147483648", "4294967296", "99999999",
        "-1", "0", "-0.5", "1e-45", "3.4e38", "NaN", "Infinity", "-Infinity", "1e999", "0x10"};

    private static final Pattern NUMBER = Pattern.compile("(?<![\\w.])-?\\d+(\\.\\d+)?([eE][-+]?\\d+)?(?![\\w.])");

    /** Cuts the bytes at a random point (possibly to nothing). */
    static byte[] truncate(byte[] bytes, Random random, StringBuilder what) {
        int at = bytes.length == 0 ? 0 : random.nextInt(bytes.length);
        what.append("truncated at byte ").append(at).append(" of ").append(bytes.length);
        return Arrays.copyOf(bytes, at);
    }

    /** Sets 1..8 random bytes to random values. */
    static byte[] randomBytes(byte[] bytes, Random random, StringBuilder what) {
        byte[] out = bytes.clone();
        if (out.length == 0) {
            what.append("empty input kept");
            return out;
        }
        int n = 1 + random.nextInt(8);
        what.append("changed bytes");
        for (int i = 0; i < n; i++) {
            int at = random.nextInt(out.length);
            out[at] = (byte) random.nextInt(256);
            what.append(' ').append(at);
        }
        return out;
    }

    static List<String> lines(String text) {
        return new ArrayList<>(Arrays.asList(text.split("\n", -1)));
    }

    static String join(List<String> lines) {
        return String.join("\n", lines);
    }

    /** Deletes 1..3 lines. */
    static String deleteLines(String text, Random random, StringBuilder what) {
        List<String> lines = lines(text);
        int n = 1 + random.nextInt(3);
        what.append("deleted lines");
        for (int i = 0; i < n && lines.size() > 1; i++) {
            int at = random.nextInt(lines.size());
            what.append(' ').append(at + 1);
            lines.remove(at);
        }
        return join(lines);
    }

    /** Duplicates a line (1..3 copies). */
    static String duplicateLine(String text, Random random, StringBuilder what) {
        List<String> lines = lines(text);
        int at = random.nextInt(lines.size());
        int copies = 1 + random.nextInt(3);
        what.append("duplicated line ").append(at + 1).append(' ').append(copies).append("x");
        for (int i = 0; i < copies; i++) {
            lines.add(at, lines.get(at));
        }
        return join(lines);
    }

    /** Swaps two lines. */
    static String swapLines(String text, Random random, StringBuilder what) {
        List<String> lines = lines(text);
        int a = random.nextInt(lines.size());
        int b = random.nextInt(lines.size());
        what.append("swapped lines ").append(a + 1).append(" and ").append(b + 1);
        String t = lines.get(a);
        lines.set(a, lines.get(b));
        lines.set(b, t);
        return join(lines);
    }

    /** Replaces 1..3 numbers by huge, negative, zero or non-finite ones. */
    static String replaceNumbers(String text, Random random, StringBuilder what) {
        List<int[]> spans = new ArrayList<>();
        Matcher m = NUMBER.matcher(text);
        while (m.find()) {
            spans.add(new int[] {m.start(), m.end()});
        }
        if (spans.isEmpty()) {
            what.append("no number to replace");
            return text;
        }
        int n = 1 + random.nextInt(3);
        List<int[]> chosen = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            int[] span = spans.get(random.nextInt(spans.size()));
            if (chosen.stream().noneMatch(c -> c[0] == span[0])) {
                chosen.add(new int[] {span[0], span[1], random.nextInt(ODD_NUMBERS.length)});
            }
        }
        chosen.sort(Comparator.comparingInt((int[] c) -> c[0]).reversed());
        StringBuilder out = new StringBuilder(text);
        what.append("numbers replaced:");
        for (int[] c : chosen) {
            int line = 1 + (int) text.substring(0, c[0]).chars().filter(ch -> ch == '\n').count();
            what.append(" line ").append(line).append(' ').append(text, c[0], c[1]).append(" -> ").append(ODD_NUMBERS[c[2]]);
            out.replace(c[0], c[1], ODD_NUMBERS[c[2]]);
        }
        return out.toString();
    }

    /** Inserts {@code line} before a random line. */
    static String insertLine(String text, String line, Random random, StringBuilder what) {
        List<String> lines = lines(text);
        int at = random.nextInt(lines.size() + 1);
        what.append("inserted '").append(line).append("' at line ").append(at + 1);
        lines.add(at, line);
        return join(lines);
    }

    // ------------------------------------------------------------------ running

    /** What one case did: what it returned or threw, and what was written to the process's two standard streams. */
    record Outcome(Throwable thrown, String out, String err) {
        boolean ok() {
            return thrown == null;
        }

        /** How the input was refused (fails unless it was, in one line, as the command line needs it). */
        Failure failure() {
            return Failure.of(thrown);
        }
    }

    /** A typed call under test: a job, the trainer, a loader, given the process's captured streams. */
    interface Call {
        void run(PrintStream out, PrintStream err) throws Exception;
    }

    /** The process's standard streams are swapped for one case at a time. */
    private static final Object STREAMS = new Object();

    /**
     * Runs the typed {@code call} with the process's standard streams captured (and handed to it), so
     * that whatever Sunflow or Weka print directly is seen too. Fails when it takes longer than the limit.
     */
    static Outcome run(String description, Call call) {
        synchronized (STREAMS) {
            PrintStream originalOut = System.out;
            PrintStream originalErr = System.err;
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            ByteArrayOutputStream err = new ByteArrayOutputStream();
            PrintStream capturedOut = new PrintStream(out, true, StandardCharsets.UTF_8);
            PrintStream capturedErr = new PrintStream(err, true, StandardCharsets.UTF_8);
            System.setOut(capturedOut);
            System.setErr(capturedErr);
            Future<Throwable> run = RUNNER.submit(() -> {
                try {
                    call.run(capturedOut, capturedErr);
                    return null;
                } catch (Exception | VirtualMachineError e) {
                    return e;
                }
            });
            try {
                Throwable thrown = run.get(LIMIT_SECONDS, TimeUnit.SECONDS);
                return new Outcome(thrown, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
            } catch (TimeoutException e) {
                run.cancel(true);
                return fail("took longer than " + LIMIT_SECONDS + " s: " + description);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return fail("interrupted: " + description);
            } catch (ExecutionException e) {
                return fail("threw what the command line cannot report (" + e.getCause() + "): " + description,
                    e.getCause());
            } finally {
                System.setOut(originalOut);
                System.setErr(originalErr);
            }
        }
    }

    /** Renders {@code job} as {@link #run} runs a call. */
    static Outcome render(String description, RenderJob job) {
        return run(description, (out, err) -> job.run(out, err));
    }

    // ------------------------------------------------------------------ the tally

    private static final java.util.Map<String, java.util.Map<String, Integer>> TALLY = new java.util.concurrent.ConcurrentHashMap<>();

    /**
     * Counts a case's outcome: the exit code the command line ends with for it and, on failure, the
     * kind of error (the message's first words).
     */
    static void tally(String kind, Outcome r) {
        String outcome = "exit 0";
        if (!r.ok()) {
            Failure failure = Failure.of(r.thrown());
            String line = failure.message().replaceAll("/[^ ,:;]*/", "").replaceAll("[0-9]+", "N");
            outcome = "exit " + failure.kind().exitCode() + ": " + line.substring(0, Math.min(60, line.length()));
        }
        TALLY.computeIfAbsent(kind, k -> new java.util.TreeMap<>()).merge(outcome, 1, Integer::sum);
    }

    /** Writes the tally of one kind to target/fuzz-report/KIND.txt (the figures of docs/robustness.md). */
    static void writeTally(String kind) throws IOException {
        java.util.Map<String, Integer> counts = TALLY.getOrDefault(kind, java.util.Map.of());
        int total = counts.values().stream().mapToInt(Integer::intValue).sum();
        StringBuilder text = new StringBuilder(kind + ": " + total + " cases\n");
        counts.entrySet().stream().sorted(java.util.Map.Entry.<String, Integer>comparingByValue().reversed())
            .forEach(e -> text.append(String.format("%6d  %s%n", e.getValue(), e.getKey())));
        Path folder = PROJECT.resolve("target/fuzz-report");
        Files.createDirectories(folder);
        Files.writeString(folder.resolve(kind + ".txt"), text.toString());
    }

    // ------------------------------------------------------------------ the oracle

    /** What a successful case must have written. */
    interface Written {
        void check(Path file) throws IOException;
    }

    /** A decodable image. */
    static final Written IMAGE = file -> {
        BufferedImage image = ImageIO.read(file.toFile());
        assertNotNull(image, "written image does not decode: " + file);
    };

    /**
     * The oracle. {@code outputs} are the files a successful call writes into {@code outDir} (each
     * checked by {@code written}; their siblings ending {@code .json} are allowed). A refused input is
     * an exception the command line reports as one line with exit 1 or 2 ({@link Failure}), with
     * nothing else printed and no file left. Never a stack trace; {@code inputDir} must be left
     * without temporary files. On failure the input is kept under target/fuzz-failures.
     */
    static void check(String description, Outcome r, Path outDir, Path inputDir, Path input, Written written,
        String... outputs) throws IOException {
        try {
            String all = r.out() + r.err();
            assertFalse(all.contains("\tat ") || all.contains("Exception in thread"), "stack trace");
            List<Path> files = filesIn(outDir);
            if (r.ok()) {
                for (String name : outputs) {
                    Path file = outDir.resolve(name);
                    assertTrue(Files.isRegularFile(file) && Files.size(file) > 0, "returned without " + name);
                    written.check(file);
                }
                for (Path file : files) {
                    String name = file.getFileName().toString();
                    boolean expected = Arrays.stream(outputs).anyMatch(o -> name.equals(o) || name.equals(o + ".json"));
                    assertTrue(expected, "unexpected file written: " + name);
                }
            } else {
                r.failure();
                assertEquals("", r.err().strip(), "nothing printed beside the error line");
                assertEquals("", r.out(), "nothing on standard output on failure");
                assertEquals(List.of(), files, "no file left on failure");
            }
            List<Path> temporary = filesIn(inputDir).stream().filter(p -> p.getFileName().toString().startsWith(".")).toList();
            assertEquals(List.of(), temporary, "temporary files left beside the input");
        } catch (AssertionError e) {
            Path kept = keep(description, input);
            throw new AssertionError(e.getMessage() + "\ncase: " + description + "\ninput kept as " + kept + "\nthrown: "
                + r.thrown() + "\nstdout:\n" + r.out() + "\nstderr:\n" + r.err(), e);
        }
    }

    private static Path keep(String description, Path input) throws IOException {
        Files.createDirectories(FAILURES);
        String name = description.replaceAll("[^A-Za-z0-9_.-]+", "_");
        name = name.substring(0, Math.min(80, name.length())) + "-" + input.getFileName();
        Path kept = FAILURES.resolve(name);
        if (Files.isRegularFile(input)) {
            Files.copy(input, kept, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        }
        return kept;
    }

    static List<Path> filesIn(Path folder) throws IOException {
        try (Stream<Path> files = Files.list(folder)) {
            return files.sorted().toList();
        }
    }

    /** Deletes the folder's files (not recursive: case folders are flat). */
    static void clear(Path folder) throws IOException {
        for (Path file : filesIn(folder)) {
            if (Files.isDirectory(file)) {
                try (Stream<Path> inner = Files.walk(file)) {
                    for (Path p : inner.sorted(Comparator.reverseOrder()).toList()) {
                        Files.delete(p);
                    }
                }
            } else {
                Files.delete(file);
            }
        }
    }

    /** Copies a folder tree. */
    static void copyTree(Path from, Path to) throws IOException {
        try (Stream<Path> files = Files.walk(from)) {
            for (Path source : files.toList()) {
                Path target = to.resolve(from.relativize(source).toString());
                if (Files.isDirectory(source)) {
                    Files.createDirectories(target);
                } else {
                    Files.copy(source, target);
                }
            }
        }
    }
}
