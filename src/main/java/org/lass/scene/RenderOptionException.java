package org.lass.scene;

/**
 * A render option has a value lass cannot use (unknown sampler or filter, impossible resolution,
 * unknown output format...). The CLI treats it as a usage error.
 */
public class RenderOptionException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    public RenderOptionException(String message) {
        super(message);
    }
}
