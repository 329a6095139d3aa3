package org.lass.scene;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * What a {@code .sc} parse on this thread found, carried from the parser and its checking API to
 * {@link SceneLoader}: problems, the texture files named (for the decode check after the parse), the
 * files parsed (for the scene's {@link SceneSet}), and
 * the Sunflow errors a problem already explains. Sunflow's parser is created by name and nested for
 * includes, so these are per thread, not per parser; each {@code take} returns what was recorded and
 * clears it.
 */
final class ParseProblems {
    private static final ThreadLocal<List<String>> PROBLEMS = ThreadLocal.withInitial(ArrayList::new);
    /** Resolved texture file name to where the scene names it ("file, line N"), for later checks. */
    private static final ThreadLocal<Map<String, String>> TEXTURES = ThreadLocal.withInitial(LinkedHashMap::new);
    private static final ThreadLocal<Set<String>> EXPLAINED = ThreadLocal.withInitial(HashSet::new);
    /** Every {@code .sc} file parsed, in the order its parse began (the main file first, then its includes). */
    private static final ThreadLocal<List<String>> PARSED = ThreadLocal.withInitial(ArrayList::new);

    private ParseProblems() {
    }

    /** Records a problem ("file, line N: what"). */
    static void add(String problem) {
        PROBLEMS.get().add(problem);
    }

    /** Problems recorded on this thread since the last call, cleared by the call. */
    static List<String> takeProblems() {
        List<String> problems = new ArrayList<>(PROBLEMS.get());
        PROBLEMS.get().clear();
        return problems;
    }

    /** Records a texture file the scene names, unless it is recorded already. */
    static void addTexture(String resolved, String place) {
        TEXTURES.get().putIfAbsent(resolved, place);
    }

    /** Texture files named on this thread since the last call (resolved name to place), cleared by the call. */
    static Map<String, String> takeTexturePlaces() {
        Map<String, String> places = new LinkedHashMap<>(TEXTURES.get());
        TEXTURES.get().clear();
        return places;
    }

    /** Records that the parse of the {@code .sc} file {@code filename} begins (for {@link SceneSet}). */
    static void addParsed(String filename) {
        PARSED.get().add(filename);
    }

    /** The {@code .sc} files parsed on this thread since the last call, in order, cleared by the call. */
    static List<String> takeParsed() {
        List<String> parsed = new ArrayList<>(PARSED.get());
        PARSED.get().clear();
        return parsed;
    }

    /** Marks a Sunflow message as explained; false when it was already. */
    static boolean explain(String message) {
        return EXPLAINED.get().add(message);
    }

    /** Marks Sunflow messages as explained by a problem already recorded. */
    static void explainAll(List<String> messages) {
        EXPLAINED.get().addAll(messages);
    }

    /** Sunflow errors already reported as part of a texture problem on this thread, cleared by the call. */
    static Set<String> takeExplained() {
        Set<String> explained = new HashSet<>(EXPLAINED.get());
        EXPLAINED.get().clear();
        return explained;
    }

    /** "file, line N", or the file alone when the line is not known (0). */
    static String where(String filename, int line) {
        return line > 0 ? filename + ", line " + line : filename;
    }
}
