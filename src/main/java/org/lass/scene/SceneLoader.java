package org.lass.scene;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.codehaus.commons.compiler.CompileException;
import org.codehaus.commons.compiler.Location;
import org.codehaus.janino.ClassBodyEvaluator;
import org.lass.io.Sha256;
import org.sunflow.SunflowAPI;
import org.sunflow.system.UI;

/**
 * Loads {@code .sc}, {@code .sca}, {@code .scb} and {@code .java} scene files into a
 * {@link LoadedScene}. Every problem Sunflow would only print (a parse error, an include or a
 * texture that is missing, an exception in a scene script) becomes a {@link SceneException}
 * with a one-line message naming the file and, where known, the line.
 *
 * <p>A {@code .java} scene is a class body extending {@link SunflowAPI} that defines
 * {@code public void build()}, as in upstream Sunflow; it is compiled with Janino.
 */
public final class SceneLoader {
    /** Packages a scene script may use without importing them. */
    private static final String[] SCRIPT_IMPORTS = {
        "org.sunflow.*", "org.sunflow.core.*", "org.sunflow.core.camera.*", "org.sunflow.core.light.*",
        "org.sunflow.core.primitive.*", "org.sunflow.core.shader.*", "org.sunflow.core.tesselatable.*",
        "org.sunflow.image.Color", "org.sunflow.math.*", "org.sunflow.system.UI",
    };

    private SceneLoader() {
    }

    /** Sunflow's frame number when no {@code -anim} range is given. */
    public static final int DEFAULT_FRAME = 1;

    /** Loads and builds the scene in {@code file} at Sunflow's default frame. */
    public static LoadedScene load(Path file) {
        return load(file, DEFAULT_FRAME);
    }

    /**
     * Loads and builds the scene in {@code file} at {@code frame}: a {@code .java} scene reads it
     * with {@code currentFrame()} in {@code build()}; {@code .sc} files have no frames.
     */
    public static LoadedScene load(Path file, int frame) {
        if (!Files.exists(file)) {
            throw new SceneException("scene file not found: " + file);
        }
        if (!Files.isRegularFile(file) || !Files.isReadable(file)) {
            throw new SceneException("scene file is not a readable file: " + file);
        }
        String name = file.getFileName().toString();
        String extension = name.contains(".") ? name.substring(name.lastIndexOf('.') + 1).toLowerCase(Locale.ROOT) : "";
        byte[] bytes;
        try {
            bytes = Files.readAllBytes(file);
        } catch (IOException e) {
            throw new SceneException("cannot read scene file " + file + ": " + e.getMessage(), e);
        }
        SunflowPlugins.ensureParsers();
        SunflowAPI api = switch (extension) {
            case "sc", "sca", "scb" -> loadSceneFile(file);
            case "java" -> loadScript(file, new String(bytes, StandardCharsets.UTF_8), frame);
            default -> throw new SceneException("unknown scene type \"" + name
                    + "\" (expected .sc, .sca, .scb or .java)");
        };
        boolean animated = api instanceof FrameAwareApi script && script.frameRead();
        SceneSet set = SceneSet.of(file, extension, ParseProblems.takeParsed(), cachedTextures(api).keySet());
        return new LoadedScene(api, file, sha256(bytes), frame, animated, set);
    }

    private static SunflowAPI loadSceneFile(Path file) {
        SunflowAPI api = new SunflowAPI();
        addSearchPaths(api, file);
        ParseProblems.takeProblems();
        ParseProblems.takeTexturePlaces();
        ParseProblems.takeExplained();
        ParseProblems.takeParsed();
        List<String> problems = new ArrayList<>();
        boolean ok;
        try (SunflowLog.Capture capture = SunflowLog.capture()) {
            ok = quietly(() -> api.include(file.toAbsolutePath().toString()));
            problems.addAll(ParseProblems.takeProblems());
            collectProblems(capture, problems);
            if (problems.isEmpty() && !ok) {
                problems.add("Sunflow could not parse " + file);
            }
        } catch (RuntimeException e) {
            ParseProblems.takeProblems();
            ParseProblems.takeTexturePlaces();
            throw new SceneException("malformed scene " + file + ": " + e, e);
        }
        if (!problems.isEmpty()) {
            throw new SceneException("malformed scene: " + joined(shorten(file, problems)));
        }
        problems.addAll(undecodableTextures(api, file, ParseProblems.takeTexturePlaces()));
        if (!problems.isEmpty()) {
            throw new SceneException("bad texture: " + joined(shorten(file, problems)));
        }
        api.build();
        checkBounds(api, file);
        return api;
    }

    /**
     * Largest coordinate accepted in the scene's geometry. Sunflow's ray traversal (its bounding
     * interval hierarchy, in floats) never ends once geometry reaches far beyond the rest: a cylinder
     * moved to x = 1e32 hangs the stock sampler, and beside objects of a tenth of a unit a sphere
     * of radius 1e11 does (1e10 renders 8x6 pixels in 0.04 s). 1e9 leaves a margin, and no real
     * scene comes near it (a sky is a light, not geometry).
     */
    static final float MAX_COORDINATE = 1e9f;

    /** Fails naming an instance whose world bounds are not finite or beyond {@link #MAX_COORDINATE}. */
    private static void checkBounds(SunflowAPI api, Path file) {
        for (java.util.Map.Entry<String, org.sunflow.core.Instance> entry : instances(api).entrySet()) {
            // What Sunflow computes when the render starts (from control points, or the tessellation).
            try {
                entry.getValue().updateBounds();
            } catch (RuntimeException e) {
                continue; // the render reports it
            }
            org.sunflow.math.BoundingBox bounds = entry.getValue().getBounds();
            if (bounds == null || bounds.isEmpty()) {
                continue;
            }
            org.sunflow.math.Point3 min = bounds.getMinimum();
            org.sunflow.math.Point3 max = bounds.getMaximum();
            float[] values = {min.x, min.y, min.z, max.x, max.y, max.z};
            for (int i = 0; i < values.length; i++) {
                if (!(Math.abs(values[i]) <= MAX_COORDINATE)) {
                    String name = entry.getKey().endsWith(".instance")
                            ? entry.getKey().substring(0, entry.getKey().length() - ".instance".length()) : entry.getKey();
                    throw new SceneException(file + ": object \"" + name + "\" reaches " + "xyz".charAt(i % 3) + " = "
                            + values[i] + ", beyond the +-" + MAX_COORDINATE + " Sunflow can trace: check its transform"
                            + " and coordinates");
                }
            }
        }
    }

    /** The scene's instances by name (Sunflow keeps its object table private). */
    private static java.util.Map<String, org.sunflow.core.Instance> instances(SunflowAPI api) {
        try {
            java.lang.reflect.Field objectsField = SunflowAPI.class.getDeclaredField("renderObjects");
            objectsField.setAccessible(true);
            Object objects = objectsField.get(api);
            java.lang.reflect.Field mapField = objects.getClass().getDeclaredField("renderObjects");
            mapField.setAccessible(true);
            org.sunflow.util.FastHashMap<?, ?> map = (org.sunflow.util.FastHashMap<?, ?>) mapField.get(objects);
            java.util.Map<String, org.sunflow.core.Instance> instances = new java.util.TreeMap<>();
            java.lang.reflect.Field objField = null;
            for (org.sunflow.util.FastHashMap.Entry<?, ?> entry : map) {
                Object handle = entry.getValue();
                if (objField == null) {
                    objField = handle.getClass().getDeclaredField("obj");
                    objField.setAccessible(true);
                }
                if (objField.get(handle) instanceof org.sunflow.core.Instance instance) {
                    instances.put(String.valueOf(entry.getKey()), instance);
                }
            }
            return instances;
        } catch (ReflectiveOperationException | RuntimeException e) {
            throw new IllegalStateException("cannot read the scene's objects from this Sunflow build"
                    + " (SunflowAPI.renderObjects missing): " + e, e);
        }
    }

    /** Problems shown in one error line; the rest are counted. */
    static final int PROBLEMS_SHOWN = 3;

    private static String joined(List<String> problems) {
        if (problems.size() <= PROBLEMS_SHOWN) {
            return String.join("; ", problems);
        }
        return String.join("; ", problems.subList(0, PROBLEMS_SHOWN)) + "; and " + (problems.size() - PROBLEMS_SHOWN)
                + " more";
    }

    /**
     * Decodes every texture the scene's shaders, modifiers and lights asked Sunflow for, now rather
     * than in the middle of the render (where Sunflow's readers throw in a render thread or fall back
     * to black). The decoded bitmaps stay in the scene's texture cache, so the render reuses them.
     *
     * @param places resolved file name to where the scene names it, when the parser saw it
     */
    private static List<String> undecodableTextures(SunflowAPI api, Path sceneFile, java.util.Map<String, String> places) {
        List<String> problems = new ArrayList<>();
        for (java.util.Map.Entry<String, org.sunflow.core.Texture> entry : cachedTextures(api).entrySet()) {
            String name = entry.getKey();
            String place = places.getOrDefault(name, sceneFile + ": texture \"" + name + "\"");
            if (!Files.isRegularFile(Path.of(name))) {
                problems.add(place + " not found");
                continue;
            }
            int[] size = org.lass.image.ImageIo.size(Path.of(name));
            if (size != null && 8L * size[0] * size[1] > Runtime.getRuntime().maxMemory() / 2) {
                problems.add(place + " is " + size[0] + "x" + size[1] + " pixels by its header, too large for the "
                        + RenderBudget.heapText() + " heap");
                continue;
            }
            String failure;
            try (SunflowLog.Capture capture = SunflowLog.capture()) {
                org.sunflow.image.Bitmap bitmap = entry.getValue().getBitmap();
                List<String> errors = capture.errors();
                failure = !errors.isEmpty() ? errors.get(errors.size() - 1)
                        : bitmap == null || bitmap instanceof org.sunflow.image.formats.BitmapBlack ? "no image data" : null;
            } catch (RuntimeException e) {
                // Sunflow's PNG and JPEG readers dereference the null that ImageIO returns for non-images.
                failure = e instanceof NullPointerException ? "it does not decode as an image" : e.toString();
            }
            if (failure != null) {
                problems.add(place + " is not an image Sunflow can read: " + failure);
            }
        }
        return problems;
    }

    @SuppressWarnings("unchecked")
    private static java.util.Map<String, org.sunflow.core.Texture> cachedTextures(SunflowAPI api) {
        try {
            java.lang.reflect.Field field = org.sunflow.core.TextureCache.class.getDeclaredField("textures");
            field.setAccessible(true);
            org.sunflow.core.TextureCache cache = api.getTextureCache();
            synchronized (cache) {
                return new java.util.TreeMap<>((java.util.Map<String, org.sunflow.core.Texture>) field.get(cache));
            }
        } catch (ReflectiveOperationException | RuntimeException e) {
            throw new IllegalStateException("cannot read the scene's textures from this Sunflow build"
                    + " (TextureCache.textures missing): " + e, e);
        }
    }

    private static SunflowAPI loadScript(Path file, String source, int frame) {
        String fileName = file.toString();
        ClassBodyEvaluator evaluator = new ClassBodyEvaluator();
        evaluator.setParentClassLoader(SunflowAPI.class.getClassLoader());
        evaluator.setExtendedClass(FrameAwareApi.class);
        evaluator.setDefaultImports(SCRIPT_IMPORTS);
        evaluator.setClassName("LassSceneScript");
        evaluator.setDebuggingInformation(true, true, true);
        SunflowAPI api;
        try {
            evaluator.cook(fileName, new StringReader(source));
            api = (SunflowAPI) evaluator.getClazz().getDeclaredConstructor().newInstance();
        } catch (CompileException e) {
            throw new SceneException("compile error in " + describe(e.getLocation(), fileName) + ": "
                    + withoutLocation(e), e);
        } catch (IOException | ReflectiveOperationException | RuntimeException e) {
            throw new SceneException("cannot compile scene script " + fileName + ": " + e, e);
        }
        addSearchPaths(api, file);
        api.currentFrame(frame);
        ParseProblems.takeProblems();
        ParseProblems.takeTexturePlaces();
        ParseProblems.takeExplained();
        ParseProblems.takeParsed();
        List<String> problems = new ArrayList<>();
        try (SunflowLog.Capture capture = SunflowLog.capture()) {
            try {
                quietly(() -> {
                    api.build();
                    return true;
                });
            } catch (RuntimeException | LinkageError | AssertionError e) {
                throw new SceneException("scene script " + fileName + " failed in build()"
                        + scriptLine(e, fileName) + ": " + e, e);
            }
            problems.addAll(ParseProblems.takeProblems());
            collectProblems(capture, problems);
        }
        if (!problems.isEmpty()) {
            throw new SceneException("scene script " + fileName + ": " + joined(problems));
        }
        problems.addAll(undecodableTextures(api, file, ParseProblems.takeTexturePlaces()));
        if (!problems.isEmpty()) {
            throw new SceneException("bad texture: " + joined(problems));
        }
        checkBounds(api, file);
        return api;
    }

    private static void addSearchPaths(SunflowAPI api, Path file) {
        Path folder = file.toAbsolutePath().getParent();
        api.searchpath("include", folder.toString());
        api.searchpath("texture", folder.toString());
    }

    /** Errors, and warnings about things Sunflow did not recognise or find, count as problems. */
    private static void collectProblems(SunflowLog.Capture capture, List<String> problems) {
        java.util.Set<String> explained = ParseProblems.takeExplained();
        for (SunflowLog.Message message : capture.messages()) {
            if (explained.contains(message.text())) {
                continue;
            }
            if (LineTrackingScParser.isProblem(message) && problems.stream().noneMatch(p -> p.endsWith(message.text()))) {
                problems.add(message.text());
            }
        }
    }

    /** Problem lines start with the absolute path of their file; show the one given instead. */
    private static List<String> shorten(Path file, List<String> problems) {
        String absolute = file.toAbsolutePath().toString();
        return problems.stream()
                .map(p -> p.startsWith(absolute) ? file + p.substring(absolute.length()) : p)
                .toList();
    }

    private interface Action {
        boolean run();
    }

    /**
     * Runs Sunflow with this thread's standard error held back: its parser prints stack traces
     * there. They are shown at verbosity 4 only; the problems themselves are reported through
     * exceptions. Other threads' output passes untouched (see {@link ThreadStandardError}).
     */
    private static boolean quietly(Action action) {
        ByteArrayOutputStream held = new ByteArrayOutputStream();
        try {
            return ThreadStandardError.hold(held, action::run);
        } finally {
            if (SunflowLog.install().verbosity() >= 4 && held.size() > 0) {
                System.err.print(held.toString(java.nio.charset.Charset.defaultCharset()));
            }
        }
    }

    private static String describe(Location location, String fileName) {
        if (location == null) {
            return fileName;
        }
        String file = location.getFileName() != null ? location.getFileName() : fileName;
        return file + ", line " + location.getLineNumber() + ", column " + location.getColumnNumber();
    }

    private static String withoutLocation(CompileException e) {
        String message = String.valueOf(e.getMessage());
        Location location = e.getLocation();
        if (location != null) {
            String prefix = location.toString();
            if (message.startsWith(prefix)) {
                message = message.substring(prefix.length());
                if (message.startsWith(":")) {
                    message = message.substring(1).trim();
                }
            }
        }
        return message;
    }

    /** ", line N" for the deepest frame of the script in the exception's stack, if any. */
    private static String scriptLine(Throwable e, String fileName) {
        String simpleName = Path.of(fileName).getFileName().toString();
        for (StackTraceElement frame : e.getStackTrace()) {
            String frameFile = frame.getFileName();
            if (frameFile != null && frame.getLineNumber() > 0
                    && (frameFile.equals(fileName) || frameFile.equals(simpleName))) {
                return " at line " + frame.getLineNumber();
            }
        }
        return "";
    }

    static String sha256(byte[] bytes) {
        return Sha256.hex(bytes);
    }
}
