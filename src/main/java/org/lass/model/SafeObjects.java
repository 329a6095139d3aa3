package org.lass.model;

import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.io.InvalidClassException;
import java.io.ObjectInputFilter;
import java.io.ObjectInputStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;

/**
 * Reads Java-serialized models through an allow-list, so that a shared model file cannot make
 * this JVM build objects of arbitrary classes (CWE-502). Allowed: Weka's classes, lass's
 * {@link ConstantClassifier}, the boxed primitives and strings, {@code java.io.File} (a field of
 * Weka's cost-sensitive wrapper), {@code java.util} collections and arrays of any of these or of
 * primitives; everything else is refused by name. Depth,
 * references, array lengths and bytes are bounded.
 */
public final class SafeObjects {
    static final long MAX_DEPTH = 5_000;
    static final long MAX_REFERENCES = 50_000_000;
    static final long MAX_ARRAY = 200_000_000;
    static final long MAX_BYTES = 1L << 30;

    private static final Set<String> JAVA_LANG = Set.of("java.lang.Number", "java.lang.Integer", "java.lang.Long",
        "java.lang.Double", "java.lang.Float", "java.lang.Short", "java.lang.Byte", "java.lang.Boolean",
        "java.lang.Character", "java.lang.String", "java.lang.Enum", "java.lang.Object",
        // Weka's CostSensitiveClassifier keeps the folder of its cost matrices as a File (a path, no I/O on reading).
        "java.io.File");

    private SafeObjects() {
    }

    /** A class the filter refused, by name. */
    public static final class RefusedClassException extends InvalidClassException {
        RefusedClassException(String className) {
            super(className, "class not allowed in a model file");
        }
    }

    /** The allow-list filter (also usable on a caller's stream). */
    public static final ObjectInputFilter FILTER = info -> {
        if (info.depth() > MAX_DEPTH || info.references() > MAX_REFERENCES || info.streamBytes() > MAX_BYTES
            || (info.serialClass() != null && info.serialClass().isArray() && info.arrayLength() > MAX_ARRAY)) {
            return ObjectInputFilter.Status.REJECTED;
        }
        Class<?> c = info.serialClass();
        if (c == null) {
            return ObjectInputFilter.Status.UNDECIDED;
        }
        while (c.isArray()) {
            c = c.getComponentType();
        }
        return allowed(c) ? ObjectInputFilter.Status.ALLOWED : ObjectInputFilter.Status.REJECTED;
    };

    static boolean allowed(Class<?> c) {
        if (c.isPrimitive()) {
            return true;
        }
        String name = c.getName();
        if (name.startsWith("weka.") || name.equals(ConstantClassifier.class.getName()) || JAVA_LANG.contains(name)) {
            return true;
        }
        // java.util itself, not its subpackages (no java.util.concurrent, no java.util.logging ...).
        return name.startsWith("java.util.") && name.indexOf('.', "java.util.".length()) < 0;
    }

    /** Reads one object through the filter; a refused class gives an exception naming it. */
    public static Object readOne(InputStream in) throws IOException, ClassNotFoundException {
        try (ObjectInputStream objects = open(in)) {
            return objects.readObject();
        }
    }

    /** Reads every object up to the end of the stream (as Weka's SerializationHelper.readAll does), filtered. */
    public static Object[] readAll(InputStream in) throws IOException, ClassNotFoundException {
        List<Object> out = new ArrayList<>();
        try (ObjectInputStream objects = open(in)) {
            while (true) {
                try {
                    out.add(objects.readObject());
                } catch (EOFException end) {
                    break;
                }
            }
        }
        return out.toArray();
    }

    private static ObjectInputStream open(InputStream in) throws IOException {
        ObjectInputStream objects = new ObjectInputStream(in) {
            @Override
            protected Class<?> resolveClass(java.io.ObjectStreamClass desc) throws IOException, ClassNotFoundException {
                // Refuse by name before the class is even loaded (no static initialiser runs).
                String name = desc.getName();
                String element = name;
                while (element.startsWith("[")) {
                    element = element.substring(1);
                }
                if (element.startsWith("L") && element.endsWith(";")) {
                    element = element.substring(1, element.length() - 1);
                }
                boolean primitiveArray = name.startsWith("[") && element.length() == 1;
                if (!primitiveArray && !nameAllowed(element)) {
                    throw new RefusedClassException(element);
                }
                return super.resolveClass(desc);
            }
        };
        objects.setObjectInputFilter(FILTER);
        return objects;
    }

    static boolean nameAllowed(String name) {
        if (name.startsWith("weka.") || name.equals(ConstantClassifier.class.getName()) || JAVA_LANG.contains(name)) {
            return true;
        }
        return name.startsWith("java.util.") && name.indexOf('.', "java.util.".length()) < 0;
    }
}
