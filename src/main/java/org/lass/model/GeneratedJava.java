package org.lass.model;

import org.codehaus.janino.SimpleCompiler;

/** What the compiled back ends share: Java literals for Weka's numbers, method sizes, Janino. */
final class GeneratedJava {
    /**
     * Tree nodes emitted into one generated method before the rest goes into further methods.
     * HotSpot does not JIT-compile methods over 8000 bytes of bytecode (HugeMethodLimit); a node
     * takes about 15, so larger chunks would leave big trees interpreted and slower than Weka.
     */
    static final int NODES_PER_METHOD = 200;

    private GeneratedJava() {
    }

    /** A double literal that reads back to exactly {@code v}. */
    static String literal(double v) {
        if (Double.isNaN(v)) {
            return "Double.NaN";
        }
        if (Double.isInfinite(v)) {
            return v > 0 ? "Double.POSITIVE_INFINITY" : "Double.NEGATIVE_INFINITY";
        }
        // Double.toString round-trips exactly; the D suffix keeps it a double literal.
        return Double.toString(v) + "D";
    }

    /** Compiles {@code source} with Janino (lass's classes visible to it) and loads class {@code name}. */
    static Class<?> compile(String source, String name) throws Exception {
        SimpleCompiler compiler = new SimpleCompiler();
        compiler.setParentClassLoader(GeneratedJava.class.getClassLoader());
        compiler.cook(source);
        return compiler.getClassLoader().loadClass(name);
    }
}
