package org.lass.features;

import java.util.Locale;

/** Which features describe a node. */
public enum FeatureSet {
    /** The paper's: the node's level and the display colours of its four corners (13 numbers). */
    PAPER,
    /** The paper's plus object-space knowledge: instance, shader, normals, contrast, alpha. */
    EXTENDED;

    public String id() {
        return name().toLowerCase(Locale.ROOT);
    }

    public static FeatureSet parse(String text) {
        for (FeatureSet f : values()) {
            if (f.id().equalsIgnoreCase(text.trim())) {
                return f;
            }
        }
        throw new IllegalArgumentException("unknown feature set '" + text + "' (expected paper or extended)");
    }
}
