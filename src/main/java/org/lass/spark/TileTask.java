package org.lass.spark;

import java.io.Serializable;
import java.util.ArrayList;
import java.util.List;

/**
 * One Spark task: whole buckets of the frame, by index {@code bx + by * bucketsX}. Buckets are
 * dealt round-robin over the tasks in row order, so every task gets a share of each image row
 * and expensive regions spread.
 */
record TileTask(int index, int[] buckets) implements Serializable {
    /** Splits {@code buckets} buckets into at most {@code tasks} tasks, none empty. */
    static List<TileTask> split(int buckets, int tasks) {
        int n = Math.max(1, Math.min(tasks, buckets));
        List<List<Integer>> lists = new ArrayList<>();
        for (int t = 0; t < n; t++) {
            lists.add(new ArrayList<>());
        }
        for (int b = 0; b < buckets; b++) {
            lists.get(b % n).add(b);
        }
        List<TileTask> out = new ArrayList<>();
        for (int t = 0; t < n; t++) {
            out.add(new TileTask(t, lists.get(t).stream().mapToInt(Integer::intValue).toArray()));
        }
        return out;
    }

    /**
     * Splits the given buckets (a wave's, by position) into at most {@code tasks} tasks, none empty,
     * dealt round-robin in the order given.
     */
    static List<TileTask> split(int[] buckets, int tasks) {
        List<TileTask> out = new ArrayList<>();
        for (TileTask t : split(buckets.length, tasks)) {
            int[] mine = new int[t.buckets().length];
            for (int i = 0; i < mine.length; i++) {
                mine[i] = buckets[t.buckets()[i]];
            }
            out.add(new TileTask(t.index(), mine));
        }
        return out;
    }

    /** This task's buckets as a mask over all {@code total} buckets. */
    boolean[] mask(int total) {
        boolean[] mask = new boolean[total];
        for (int b : buckets) {
            mask[b] = true;
        }
        return mask;
    }
}
