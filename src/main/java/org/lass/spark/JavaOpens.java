package org.lass.spark;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;

/**
 * The JVM flags Spark needs on Java 17 ({@code --add-opens ...}), read from the resource
 * {@value #RESOURCE}: the build fills it from pom.xml's {@code spark.opens}, the one list, which
 * also opens the test JVM; the {@code lass} launcher reads the same file for the driver.
 */
final class JavaOpens {
    static final String RESOURCE = "org/lass/spark/add-opens.txt";

    private JavaOpens() {
    }

    /** The flags, separated by single spaces. */
    static String flags() {
        try (InputStream in = JavaOpens.class.getClassLoader().getResourceAsStream(RESOURCE)) {
            if (in == null) {
                throw new IllegalStateException(RESOURCE + " is not on the classpath (a build without resources?)");
            }
            String flags = new String(in.readAllBytes(), StandardCharsets.UTF_8).trim();
            if (flags.contains("${")) {
                throw new IllegalStateException(RESOURCE + " was not filled by the build: " + flags);
            }
            return String.join(" ", flags.split("\\s+"));
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + RESOURCE, e);
        }
    }
}
