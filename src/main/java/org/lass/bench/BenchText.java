package org.lass.bench;

import java.io.PrintStream;
import java.math.BigDecimal;
import java.util.Map;

/** How the bench writes numbers in settings, labels and sizes, and its progress lines. */
final class BenchText {
    private BenchText() {
    }

    /** The shortest plain decimal, no exponent, no grouping ("0.05", "20"). */
    static String plain(BigDecimal value) {
        return value.stripTrailingZeros().toPlainString();
    }

    static String trim(double v) {
        return plain(new BigDecimal(Double.toString(v)));
    }

    static String trim(float v) {
        return plain(new BigDecimal(Float.toString(v)));
    }

    /** A model's size figures as {@code key=value} pairs, whole numbers without a decimal point. */
    static String modelSize(Map<String, Object> size) {
        StringBuilder b = new StringBuilder();
        for (Map.Entry<String, Object> e : size.entrySet()) {
            if (b.length() > 0) {
                b.append(' ');
            }
            Object v = e.getValue();
            b.append(e.getKey()).append('=').append(v instanceof Double d && d == Math.rint(d) ? Long.toString(d.longValue()) : v);
        }
        return b.toString();
    }

    /** One progress line of the bench on {@code log}, flushed. */
    static void progress(PrintStream log, String what) {
        log.println("[bench] " + what);
        log.flush();
    }
}
