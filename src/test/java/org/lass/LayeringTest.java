package org.lass;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.lass.testkit.ProjectDir;

/**
 * The package layering of {@code docs/architecture.md} ("Packages and layers"), checked over the
 * imports and fully qualified {@code org.lass} names of {@code src/main/java}: a package uses only
 * packages of a lower layer, except the {@code known} violations the document lists, each of which
 * must still occur (so the document stays true when one is removed).
 */
class LayeringTest {
    private static final Pattern LAYER = Pattern.compile("^layer\\s+(\\d+)\\s+(.+)$");
    private static final Pattern KNOWN = Pattern.compile("^known\\s+(\\w+)\\s*->\\s*(\\w+)\\s*$");
    private static final Pattern REFERENCE = Pattern.compile("\\borg\\.lass\\.([a-z]+)\\.");
    private static final Pattern COMMENTS = Pattern.compile("/\\*.*?\\*/|//[^\\n]*", Pattern.DOTALL);
    private static final Pattern STRINGS = Pattern.compile("\"(?:\\\\.|[^\"\\\\\\n])*\"");

    record Layering(Map<String, Integer> layers, Set<String> known) {
    }

    static Layering documentedMap() throws IOException {
        String doc = Files.readString(ProjectDir.resolve("docs/architecture.md"));
        int begin = doc.indexOf("<!-- layers:begin -->");
        int end = doc.indexOf("<!-- layers:end -->");
        assertTrue(begin >= 0 && end > begin, "docs/architecture.md has no layers:begin/end block");
        Map<String, Integer> layers = new HashMap<>();
        Set<String> known = new TreeSet<>();
        for (String line : doc.substring(begin, end).split("\\R")) {
            Matcher layer = LAYER.matcher(line.trim());
            Matcher k = KNOWN.matcher(line.trim());
            if (layer.matches()) {
                for (String p : layer.group(2).trim().split("\\s+")) {
                    assertEquals(null, layers.put(p, Integer.parseInt(layer.group(1))), "package twice in the map: " + p);
                }
            } else if (k.matches()) {
                known.add(k.group(1) + " -> " + k.group(2));
            }
        }
        return new Layering(layers, known);
    }

    /** Every package's uses of other lass packages, with one file that shows each. */
    static Map<String, String> actualEdges() throws IOException {
        Path root = ProjectDir.resolve("src/main/java/org/lass");
        Map<String, String> edges = new TreeMap<>();
        List<Path> files = new ArrayList<>();
        try (Stream<Path> walk = Files.walk(root)) {
            walk.filter(p -> p.toString().endsWith(".java")).forEach(files::add);
        }
        for (Path file : files) {
            String from = root.relativize(file).getName(0).toString();
            String code = STRINGS.matcher(COMMENTS.matcher(Files.readString(file)).replaceAll(" ")).replaceAll("\"\"");
            Matcher m = REFERENCE.matcher(code);
            while (m.find()) {
                String to = m.group(1);
                if (!to.equals(from)) {
                    edges.putIfAbsent(from + " -> " + to, root.relativize(file).toString());
                }
            }
        }
        return edges;
    }

    @Test
    void everyPackageIsOnTheMap() throws IOException {
        Layering map = documentedMap();
        try (Stream<Path> dirs = Files.list(ProjectDir.resolve("src/main/java/org/lass"))) {
            dirs.filter(Files::isDirectory).forEach(d -> assertTrue(map.layers().containsKey(d.getFileName().toString()),
                "package org.lass." + d.getFileName() + " is not in docs/architecture.md's layer map"));
        }
    }

    @Test
    void packagesUseOnlyLowerLayers() throws IOException {
        Layering map = documentedMap();
        List<String> upward = new ArrayList<>();
        Map<String, String> edges = actualEdges();
        edges.forEach((edge, file) -> {
            String[] ends = edge.split(" -> ");
            Integer from = map.layers().get(ends[0]);
            Integer to = map.layers().get(ends[1]);
            if (from != null && to != null && to >= from && !map.known().contains(edge)) {
                upward.add(edge + " (" + file + ")");
            }
        });
        assertTrue(upward.isEmpty(), "uses of a package on the same or a higher layer (docs/architecture.md): " + upward);
        for (String known : map.known()) {
            assertTrue(edges.containsKey(known), "the known violation '" + known
                + "' no longer occurs: remove it from docs/architecture.md's layer map");
        }
    }

    @Test
    void theCheckSeesAnUpwardImport() {
        String code = "package org.lass.grid;\nimport org.lass.cli.Main; // org.lass.spark.X in a comment\n"
            + "class A { String s = \"org.lass.gui.Y.\"; }";
        String stripped = STRINGS.matcher(COMMENTS.matcher(code).replaceAll(" ")).replaceAll("\"\"");
        Matcher m = REFERENCE.matcher(stripped);
        List<String> found = new ArrayList<>();
        while (m.find()) {
            found.add(m.group(1));
        }
        assertEquals(List.of("cli"), found, "imports count; comments and strings do not");
    }

    /**
     * The tests' shared fixture sits below the front ends: {@code src/test/java/org/lass/testkit}
     * names no front-end package (cli, spark, gui, bench), so the tests of render, sampling and
     * training reach no higher than render.
     */
    @Test
    void testkitUsesNoFrontEnd() throws IOException {
        Path testkit = ProjectDir.resolve("src/test/java/org/lass/testkit");
        List<String> found = new ArrayList<>();
        try (Stream<Path> files = Files.list(testkit)) {
            for (Path file : files.filter(p -> p.toString().endsWith(".java")).sorted().toList()) {
                String code = STRINGS.matcher(COMMENTS.matcher(Files.readString(file)).replaceAll(" ")).replaceAll("\"\"");
                Matcher m = REFERENCE.matcher(code);
                while (m.find()) {
                    if (Set.of("cli", "spark", "gui", "bench").contains(m.group(1))) {
                        found.add(file.getFileName() + " -> " + m.group(1));
                    }
                }
            }
        }
        assertEquals(List.of(), found, "testkit must not depend on a front end");
    }
}
