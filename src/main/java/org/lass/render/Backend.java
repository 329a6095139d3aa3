package org.lass.render;

import java.util.Locale;

/** {@code --backend}: which query back end answers a model's refine questions. */
public enum Backend {
    /** Compiled when the model's structure allows it, Weka otherwise. */
    AUTO,
    /** Weka's own classifier. */
    WEKA,
    /** Janino-compiled trees; an error for a model that cannot be compiled. */
    COMPILED;

    public String id() {
        return name().toLowerCase(Locale.ROOT);
    }

    @Override
    public String toString() {
        return id();
    }

    public static Backend parse(String text) {
        for (Backend b : values()) {
            if (b.id().equalsIgnoreCase(text.trim())) {
                return b;
            }
        }
        throw new IllegalArgumentException("unknown --backend '" + text + "' (expected auto, weka or compiled)");
    }
}
