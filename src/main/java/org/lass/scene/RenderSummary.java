package org.lass.scene;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The lines printed after a render: label and value, aligned. {@code render.SummaryText} fills them
 * from a typed render result; {@code lass spark} adds its own with {@link #add}.
 */
public final class RenderSummary {
    private final List<String[]> lines = new ArrayList<>();

    /** Adds one line. */
    public RenderSummary add(String label, String value) {
        lines.add(new String[] {label, value});
        return this;
    }

    /** Adds one line before the others. */
    public RenderSummary addFirst(String label, String value) {
        lines.add(0, new String[] {label, value});
        return this;
    }

    /** The value of the first line with this label, or null. */
    public String value(String label) {
        return lines.stream().filter(l -> l[0].equals(label)).map(l -> l[1]).findFirst().orElse(null);
    }

    /** The lines as text, labels padded to one width, one line each, ending with a newline. */
    public String format() {
        int width = lines.stream().mapToInt(l -> l[0].length()).max().orElse(0);
        StringBuilder text = new StringBuilder();
        for (String[] line : lines) {
            text.append(String.format(Locale.ROOT, "%-" + (width + 1) + "s %s%n", line[0] + ":", line[1]));
        }
        return text.toString();
    }

    @Override
    public String toString() {
        return format();
    }
}
