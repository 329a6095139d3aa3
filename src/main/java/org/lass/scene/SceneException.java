package org.lass.scene;

/**
 * A scene could not be loaded or rendered. The message is one line meant for the user:
 * it names the file and, where known, the line and column of the problem.
 */
public class SceneException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public SceneException(String message) {
        super(message);
    }

    public SceneException(String message, Throwable cause) {
        super(message, cause);
    }
}
