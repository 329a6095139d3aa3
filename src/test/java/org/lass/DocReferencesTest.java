package org.lass;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.lass.testkit.ProjectDir;

/**
 * The documents name only what exists: every repository path ({@code scenes/edges.sc},
 * {@code scripts/x.sh}, {@code docs/x.md}, {@code src/...}), scene or document file name, relative
 * link and lass class, named fully ({@code org.lass.cli.Main}) or partly ({@code training.Foo},
 * {@code training/Foo}, {@code Foo.java}), in README.md, models/README.md and docs/*.md. Left out:
 * docs/lab-notebook.md, a dated history that names what was there then, and what is not in the
 * repository: outputs ({@code out/}, {@code target/}), flags, file patterns ({@code *}, {@code #}).
 */
class DocReferencesTest {
    /** Named in the documents though not in the tree, each with the reason. */
    private static final Map<String, String> ALLOWED = Map.of(
        "DESIGN.md", "the project's design document, kept beside the repository, not in it");

    private static final String NOTEBOOK = "docs/lab-notebook.md";
    private static final Pattern FENCED = Pattern.compile("```.*?```", Pattern.DOTALL);
    private static final Pattern INLINE = Pattern.compile("(`+)([^`]+?)\\1");
    private static final Pattern LINK = Pattern.compile("\\]\\(([^)\\s]+)\\)");
    /** A path from the repository's root into one of its folders of sources and documents. */
    private static final Pattern REPOSITORY_PATH = Pattern.compile("(?:src|scenes|scripts|docs|models|\\.ci)/[\\w./-]*");
    /** A scene, document or script by file name alone, anywhere in the tree. */
    private static final Pattern FILE_NAME = Pattern.compile("[\\w.-]+\\.(?:sc|md|sh)|[a-z][\\w-]*\\.java");
    private static final Pattern CLASS_FILE = Pattern.compile("[A-Z]\\w*\\.java");
    private static final Pattern FULLY_QUALIFIED = Pattern.compile("\\borg\\.lass((?:\\.[a-z]\\w*)+)(?:\\.([A-Z]\\w*))?");
    private static final Pattern PARTLY_QUALIFIED = Pattern.compile("(?<![\\w./])([a-z]+)[./]([A-Z]\\w*)");
    private static final List<String> CLASS_ROOTS = List.of("src/main/java/org/lass", "src/test/java/org/lass");
    private static final List<String> CLASS_FILE_ROOTS = List.of("src/main/java/org/lass", "src/test/java/org/lass",
        "scripts");

    enum Kind { PATH, FILE_NAME, CLASS_FILE, CLASS, PACKAGE, LINK }

    /** One name a document gives: a path, a file name, a class as {@code pkg/sub/Name}, a package, a link. */
    record Reference(Kind kind, String name) {
        @Override
        public String toString() {
            return kind.name().toLowerCase() + " `" + name + "`";
        }
    }

    @Test
    void everyPathAndClassTheDocumentsNameExists() throws IOException {
        Path project = ProjectDir.path().toAbsolutePath().normalize();
        Tree tree = new Tree(project);
        Set<String> missing = new TreeSet<>();
        int checked = 0;
        for (Path document : documents(project)) {
            String relative = project.relativize(document).toString();
            for (Reference reference : referencesIn(Files.readString(document), tree.packages)) {
                checked++;
                if (!ALLOWED.containsKey(reference.name()) && !tree.has(reference, document.getParent())) {
                    missing.add(relative + ": " + reference);
                }
            }
        }
        assertTrue(checked > 100, "only " + checked + " references found: is the scanner broken?");
        assertTrue(missing.isEmpty(), "named in the documents but not in the tree (fix the document, or add the"
            + " name to ALLOWED with its reason):\n  " + String.join("\n  ", missing));
    }

    @Test
    void theScannerTakesPathsAndClassesButNotOutputsFlagsOrPatterns() {
        String markdown = String.join("\n",
            "Run `scripts/x.sh --report` on `scenes/a.sc`, then `render scenes/b.sc -aa 0 2 -o out/x.png`;",
            "results in `out/demo/` and `target/classpath.txt`, patterns `scenes/*.sc` and `docs/#x`, `src/...`.",
            "Classes `org.lass.cli.Main`, `training.Foo`, `sampling/Bar.member`, `Baz.java`, `org.lass.flags`,",
            "not `spark.master`, `model.ser`, `core.Shader` or `org.sunflow.core.Shader`. Names `glass.sc`,",
            "`spheres.java`, but not `self.sc, line 2` or `info.json`. [text](other.md#part), [web](https://x.org).",
            "```", "./lass render scenes/c.sc", "```");
        List<Reference> expected = List.of(
            new Reference(Kind.PATH, "scenes/c.sc"),
            new Reference(Kind.PATH, "scripts/x.sh"),
            new Reference(Kind.PATH, "scenes/a.sc"),
            new Reference(Kind.PATH, "scenes/b.sc"),
            new Reference(Kind.CLASS, "cli/Main"),
            new Reference(Kind.CLASS, "training/Foo"),
            new Reference(Kind.CLASS, "sampling/Bar"),
            new Reference(Kind.CLASS_FILE, "Baz.java"),
            new Reference(Kind.PACKAGE, "flags"),
            new Reference(Kind.FILE_NAME, "glass.sc"),
            new Reference(Kind.FILE_NAME, "spheres.java"),
            new Reference(Kind.LINK, "other.md"));
        assertEquals(expected, referencesIn(markdown, Set.of("cli", "training", "sampling", "model", "spark")));
    }

    /** README.md, models/README.md and docs/*.md but the lab notebook. */
    static List<Path> documents(Path project) throws IOException {
        List<Path> documents = new ArrayList<>(List.of(project.resolve("README.md"), project.resolve("models/README.md")));
        try (Stream<Path> docs = Files.list(project.resolve("docs"))) {
            docs.filter(p -> p.toString().endsWith(".md") && !p.equals(project.resolve(NOTEBOOK)))
                .sorted().forEach(documents::add);
        }
        return documents;
    }

    /** What one document names: in code blocks and inline code, and its relative links. */
    static List<Reference> referencesIn(String markdown, Set<String> packages) {
        Set<Reference> found = new LinkedHashSet<>();
        Matcher fenced = FENCED.matcher(markdown);
        while (fenced.find()) {
            scanCode(fenced.group(), false, packages, found);
        }
        String prose = FENCED.matcher(markdown).replaceAll("");
        Matcher inline = INLINE.matcher(prose);
        while (inline.find()) {
            scanCode(inline.group(2), true, packages, found);
        }
        Matcher link = LINK.matcher(prose);
        while (link.find()) {
            String target = link.group(1).replaceFirst("#.*", "");
            if (!target.isEmpty() && !target.matches("[a-zA-Z][a-zA-Z0-9+.-]*:.*")) {
                found.add(new Reference(Kind.LINK, target));
            }
        }
        return List.copyOf(found);
    }

    /** One piece of code: its repository paths, class files and lass classes; a lone file name when {@code inline}. */
    private static void scanCode(String code, boolean inline, Set<String> packages, Set<Reference> found) {
        String whole = code.trim();
        if (inline && FILE_NAME.matcher(whole).matches()) {
            found.add(new Reference(Kind.FILE_NAME, whole));
        }
        for (String word : whole.split("\\s+")) {
            String token = word.replaceAll("^[(\"']+|[.,;:)\"']+$", "");
            if (REPOSITORY_PATH.matcher(token).matches() && !word.contains("..")) {
                found.add(new Reference(Kind.PATH, token));
            } else if (CLASS_FILE.matcher(token).matches()) {
                found.add(new Reference(Kind.CLASS_FILE, token));
            }
        }
        Matcher fully = FULLY_QUALIFIED.matcher(code);
        while (fully.find()) {
            String packagePath = fully.group(1).substring(1).replace('.', '/');
            found.add(fully.group(2) == null ? new Reference(Kind.PACKAGE, packagePath)
                : new Reference(Kind.CLASS, packagePath + "/" + fully.group(2)));
        }
        Matcher partly = PARTLY_QUALIFIED.matcher(code);
        while (partly.find()) {
            if (packages.contains(partly.group(1))) {
                found.add(new Reference(Kind.CLASS, partly.group(1) + "/" + partly.group(2)));
            }
        }
    }

    /** The project's files (without .git, build output and outputs), and how a reference is found in them. */
    static final class Tree {
        private final Path project;
        private final Set<String> fileNames;
        private final Set<String> classFileNames;
        final Set<String> packages;

        Tree(Path project) throws IOException {
            this.project = project;
            this.fileNames = namesUnder(project);
            this.classFileNames = new TreeSet<>();
            for (String root : CLASS_FILE_ROOTS) {
                classFileNames.addAll(namesUnder(project.resolve(root)));
            }
            this.packages = new TreeSet<>();
            for (String root : CLASS_ROOTS) {
                try (Stream<Path> children = Files.list(project.resolve(root))) {
                    children.filter(Files::isDirectory).forEach(p -> packages.add(p.getFileName().toString()));
                }
            }
        }

        private static Set<String> namesUnder(Path root) throws IOException {
            try (Stream<Path> files = Files.walk(root)) {
                return files.filter(p -> !ignored(root.relativize(p))).filter(Files::isRegularFile)
                    .map(p -> p.getFileName().toString()).collect(Collectors.toCollection(TreeSet::new));
            }
        }

        private static boolean ignored(Path relative) {
            String first = relative.getNameCount() == 0 ? "" : relative.getName(0).toString();
            return first.equals(".git") || first.equals("out") || first.startsWith("target");
        }

        boolean has(Reference reference, Path documentFolder) {
            return switch (reference.kind()) {
                case PATH -> Files.exists(project.resolve(reference.name()));
                case FILE_NAME -> fileNames.contains(reference.name());
                case CLASS_FILE -> classFileNames.contains(reference.name());
                case CLASS -> CLASS_ROOTS.stream().anyMatch(root -> declares(project.resolve(root), reference.name()));
                case PACKAGE -> CLASS_ROOTS.stream().anyMatch(root -> Files.isDirectory(project.resolve(root)
                    .resolve(reference.name())));
                case LINK -> Files.exists(documentFolder.resolve(reference.name()).normalize());
            };
        }

        /** {@code pkg/Name}: a file Name.java in the package, or a nested type Name in one of its files. */
        private static boolean declares(Path root, String packageAndName) {
            int slash = packageAndName.lastIndexOf('/');
            Path folder = root.resolve(packageAndName.substring(0, slash));
            String name = packageAndName.substring(slash + 1);
            if (Files.exists(folder.resolve(name + ".java"))) {
                return true;
            }
            if (!Files.isDirectory(folder)) {
                return false;
            }
            Pattern declaration = Pattern.compile("\\b(?:class|record|enum|interface)\\s+" + name + "\\b");
            try (Stream<Path> files = Files.list(folder)) {
                return files.filter(p -> p.toString().endsWith(".java")).anyMatch(p -> {
                    try {
                        return declaration.matcher(Files.readString(p)).find();
                    } catch (IOException e) {
                        throw new UncheckedIOException(e);
                    }
                });
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
    }
}
