package org.lass.model;

import java.util.List;

/** A model that does not fit a render: the message names every mismatch. */
public final class ModelMismatchException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    private final List<String> mismatches;

    public ModelMismatchException(String modelName, List<String> mismatches) {
        super("model " + modelName + " does not fit this render: " + String.join("; ", mismatches));
        this.mismatches = List.copyOf(mismatches);
    }

    public List<String> mismatches() {
        return mismatches;
    }
}
