package org.lass.cli;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/** Command lines for the command line's tests, put together from shared pieces (a scene, a size, a policy). */
public final class Args {
    private Args() {
    }

    /** {@code first} followed by {@code more}, as one new array. */
    public static String[] concat(String[] first, String... more) {
        String[] all = Arrays.copyOf(first, first.length + more.length);
        System.arraycopy(more, 0, all, first.length, more.length);
        return all;
    }

    /** {@code first} followed by {@code more}, as one new list. */
    public static List<String> concat(List<String> first, List<String> more) {
        List<String> all = new ArrayList<>(first);
        all.addAll(more);
        return all;
    }
}
