package org.lass.model;

import java.io.IOException;

/** A model file that cannot be read or does not hold a lass model; the message says which and why. */
public final class ModelFileException extends IOException {
    private static final long serialVersionUID = 1L;

    public ModelFileException(String message) {
        super(message);
    }

    public ModelFileException(String message, Throwable cause) {
        super(message, cause);
    }
}
