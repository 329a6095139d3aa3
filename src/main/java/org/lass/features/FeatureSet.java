package org.lass.features;

import java.util.Locale;

/** Which features describe a node. */
public enum FeatureSet {
    /** The paper's: the node's level and the display colours of its four corners (13 numbers). */
    PAPER,
    /** The paper's plus object-space knowledge: instance, shader, normals, contrast, alpha. */
    EXTENDED,
    /**
     * The extended features plus what the neighbourhood shows: the coarse grid around the node's
     * top-level ancestor (noise, ring contrast, object changes, local variance) and, below the top
     * level, the parent's 3x3 points (its observed refinement gain, this child's share). Needs a
     * refiner that traces the bucket's coarse grid first and a refined node's five new points
     * before deciding its children (see {@link org.lass.features.FeatureExtractor}).
     */
    CONTEXT;

    /** Whether the features read samples beyond the node's corners (a context-ordered refiner). */
    public boolean needsContext() {
        return this == CONTEXT;
    }

    public String id() {
        return name().toLowerCase(Locale.ROOT);
    }

    public static FeatureSet parse(String text) {
        for (FeatureSet f : values()) {
            if (f.id().equalsIgnoreCase(text.trim())) {
                return f;
            }
        }
        throw new IllegalArgumentException("unknown feature set '" + text + "' (expected paper, extended or context)");
    }
}
