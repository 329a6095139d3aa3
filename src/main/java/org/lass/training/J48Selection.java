package org.lass.training;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Outcome of choosing J48's pruning confidence and minimum leaf size: "models only as big as a
 * scene needs". Each grid point is cross-validated on a (sub)sample; the chosen point is the
 * smallest tree whose refine-class F1 is within the tolerance of the best, among trees no larger
 * than the default (C=0.25, M=2).
 *
 * @param rows every grid point, the default included
 * @param instances instances the grid was cross-validated on
 * @param folds folds of the grid's cross-validation
 * @param bestF1 best F1 over the grid
 * @param chosenTreeSize tree size of the final model (trained on all kept data)
 * @param defaultTreeSize tree size of the default J48 trained on the same data
 * @param note what happened when the choice had to be corrected, or {@code null}
 */
public record J48Selection(List<Row> rows, long instances, int folds, double tolerance, double bestF1,
                           double chosenConfidence, int chosenMinLeaf, int chosenTreeSize, int defaultTreeSize,
                           String note) {

    /** One grid point: J48 -C confidence -M minLeaf, its CV F1 and the size of its tree on the grid sample. */
    public record Row(double confidence, int minLeaf, double f1, int treeSize, int leaves) {
    }

    public Map<String, Object> toJson() {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("instances", instances);
        m.put("folds", folds);
        m.put("tolerance", tolerance);
        m.put("bestF1", bestF1);
        m.put("chosenConfidence", chosenConfidence);
        m.put("chosenMinLeaf", chosenMinLeaf);
        m.put("chosenTreeSize", chosenTreeSize);
        m.put("defaultTreeSize", defaultTreeSize);
        m.put("note", note);
        List<Object> list = new ArrayList<>();
        for (Row r : rows) {
            Map<String, Object> row = new LinkedHashMap<>();
            row.put("confidence", r.confidence());
            row.put("minLeaf", r.minLeaf());
            row.put("f1", r.f1());
            row.put("treeSize", r.treeSize());
            row.put("leaves", r.leaves());
            list.add(row);
        }
        m.put("grid", list);
        return m;
    }
}
