package org.lass.scene;

import java.lang.reflect.InvocationHandler;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.lang.reflect.Proxy;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.sunflow.SunflowAPI;
import org.sunflow.SunflowAPIInterface;
import org.sunflow.system.UI;

/**
 * Sunflow's API as one {@code .sc} parse sees it, checking each call before Sunflow does: an integer
 * parameter above its cost limit is refused, an include must exist and not close a cycle or nest too
 * deep ({@link IncludeStack}), a texture must exist and is recorded for the decode check, and a light
 * map that does not decode where it is declared becomes a problem naming the texture. Problems go to
 * {@link ParseProblems}, placed on the line the parser is reading ({@link ParserPosition}) or the
 * line naming the value.
 */
final class CheckingApi implements InvocationHandler {
    /** Largest light, shader, GI and ambient-occlusion sample count accepted (names ending "samples" or ".sets"). */
    static final int MAX_SAMPLES = 4096;
    /** Largest photon count accepted (names ending ".emit"). */
    static final int MAX_PHOTONS = 10_000_000;
    /** Largest subdivision of a teapot, gumbo or Bezier mesh, and largest trace depth. */
    static final int MAX_SUBDIVISIONS = 64;
    static final int MAX_TRACE_DEPTH = 64;

    private final String filename;
    private final SunflowAPI real;
    private final ParserPosition position;
    private final Runnable annotateMessages;
    /** Textures named since the last shader, modifier or light (null: already reported missing). */
    private final List<String> pendingTextures = new ArrayList<>();

    private CheckingApi(String filename, SunflowAPI real, ParserPosition position, Runnable annotateMessages) {
        this.filename = filename;
        this.real = real;
        this.position = position;
        this.annotateMessages = annotateMessages;
    }

    /**
     * Wraps the API the parser of {@code filename} calls (only Sunflow's own; another is returned as
     * is). {@code annotateMessages} runs before and after each call, to place what Sunflow printed.
     */
    static SunflowAPIInterface wrap(String filename, SunflowAPIInterface api, ParserPosition position,
            Runnable annotateMessages) {
        if (!(api instanceof SunflowAPI real)) {
            return api;
        }
        return (SunflowAPIInterface) Proxy.newProxyInstance(SunflowAPIInterface.class.getClassLoader(),
                new Class<?>[] {SunflowAPIInterface.class},
                new CheckingApi(filename, real, position, annotateMessages));
    }

    /**
     * The limit of an integer parameter that sets how much work the render does, or 0 for none.
     * Sunflow takes any value: a light with 10^8 samples, 2^31 photons or a teapot subdivided 10^8
     * times renders for days or runs out of memory. The limits are far above what scenes use.
     */
    static int costLimit(String name) {
        if (name.endsWith("samples") || name.endsWith(".sets")) {
            return MAX_SAMPLES;
        }
        if (name.endsWith(".emit")) {
            return MAX_PHOTONS;
        }
        if (name.equals("subdivs")) {
            return MAX_SUBDIVISIONS;
        }
        return name.startsWith("depths.") ? MAX_TRACE_DEPTH : 0;
    }

    @Override
    public Object invoke(Object proxy, Method method, Object[] args) throws Throwable {
        position.startCounting(filename);
        annotateMessages.run();
        try {
            return handle(method, args);
        } finally {
            annotateMessages.run();
        }
    }

    /** One API call of the parser, with includes, textures and the cost of the render checked first. */
    private Object handle(Method method, Object[] args) throws Throwable {
        if (method.getName().equals("parameter") && args != null && args.length == 2 && args[0] instanceof String name
                && args[1] instanceof Integer value) {
            int limit = costLimit(name);
            if (limit > 0 && value > limit) {
                ParseProblems.add(ParseProblems.where(filename,
                        SceneFileLines.lineWithToken(filename, value.toString(), currentLine()))
                        + ": " + name + " " + value + " is above lass's limit of " + limit);
                return null;
            }
        }
        if (method.getName().equals("include") && args != null && args.length == 1) {
            String name = String.valueOf(args[0]);
            String resolved = real.resolveIncludeFilename(name);
            int line = SceneFileLines.lineMentioning(filename, name, currentLine());
            if (!Files.isRegularFile(Path.of(resolved))) {
                ParseProblems.add(ParseProblems.where(filename, line) + ": included file \"" + name + "\" not found");
                return Boolean.FALSE;
            }
            String problem = IncludeStack.includeProblem(resolved, line);
            if (problem != null) {
                ParseProblems.add(ParseProblems.where(filename, line) + ": " + problem);
                return Boolean.FALSE;
            }
        } else if (isTextureParameter(method, args)) {
            String name = String.valueOf(args[1]);
            String resolved = real.resolveTextureFilename(name);
            String place = ParseProblems.where(filename, SceneFileLines.lineMentioning(filename, name, currentLine()));
            if (!Files.isRegularFile(Path.of(resolved))) {
                ParseProblems.add(place + ": texture \"" + name + "\" not found");
                pendingTextures.add(null);
            } else {
                ParseProblems.addTexture(resolved, place + ": texture \"" + name + "\"");
                pendingTextures.add(place + ": texture \"" + name + "\"");
            }
        } else if (!method.getName().startsWith("parameter") && !pendingTextures.isEmpty()) {
            return withTextures(method, args);
        }
        return invokeReal(method, real, args);
    }

    private int currentLine() {
        return position.currentLine(filename, true);
    }

    /**
     * Runs the call that takes the pending texture parameters. A light map is decoded right there
     * (Sunflow's image-based light reads its bitmap when declared and fails with a
     * NullPointerException when it did not decode): such a failure becomes a problem naming the
     * texture, and the parse goes on.
     */
    private Object withTextures(Method method, Object[] args) throws Throwable {
        List<String> named = new ArrayList<>(pendingTextures);
        pendingTextures.clear();
        try (SunflowLog.Capture capture = SunflowLog.capture()) {
            Object result;
            RuntimeException failure = null;
            try {
                result = invokeReal(method, real, args);
            } catch (RuntimeException e) {
                Class<?> type = method.getReturnType();
                if (type.isPrimitive() && type != void.class && type != boolean.class) {
                    throw e;
                }
                failure = e;
                result = type == boolean.class ? Boolean.FALSE : null;
            }
            List<String> textureErrors = capture.messages().stream()
                    .filter(m -> m.level() == UI.PrintLevel.ERROR && m.module() == UI.Module.TEX)
                    .map(SunflowLog.Message::text).toList();
            if (failure == null && textureErrors.isEmpty()) {
                return result;
            }
            String reason = !textureErrors.isEmpty() ? textureErrors.get(0) : failure.toString();
            for (String texture : named) {
                if (texture != null) {
                    ParseProblems.add(texture + " is not an image Sunflow can read: " + reason);
                }
            }
            // What Sunflow printed about it is said by the problem above.
            ParseProblems.explainAll(capture.errors());
            return result;
        }
    }

    private static boolean isTextureParameter(Method method, Object[] args) {
        return method.getName().equals("parameter") && args != null && args.length == 2
                && args[1] instanceof String && args[0] instanceof String key
                && (key.equals("texture") || key.endsWith(".texture"));
    }

    private static Object invokeReal(Method method, Object target, Object[] args) throws Throwable {
        try {
            return method.invoke(target, args);
        } catch (InvocationTargetException e) {
            throw e.getCause();
        }
    }
}
