package org.lass.testkit;

import java.nio.file.Path;

/**
 * The lass project folder in tests: the system property {@code lass.project.dir} that the pom
 * gives Surefire, else the working directory. The one place tests look it up.
 */
public final class ProjectDir {
    private ProjectDir() {
    }

    /** The project folder as given (relative when the property is unset). */
    public static Path path() {
        return Path.of(System.getProperty("lass.project.dir", "."));
    }

    /** A path below the project folder. */
    public static Path resolve(String relative) {
        return path().resolve(relative);
    }
}
