package org.lass.bench;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.function.ToDoubleFunction;

/** The points that no other point beats on both cost (lower) and quality (higher). */
public final class Pareto {
    private Pareto() {
    }

    public static <T> List<T> front(List<T> points, ToDoubleFunction<T> cost, ToDoubleFunction<T> quality) {
        List<T> sorted = new ArrayList<>(points);
        sorted.removeIf(p -> !Double.isFinite(cost.applyAsDouble(p)) || Double.isNaN(quality.applyAsDouble(p)));
        sorted.sort(Comparator.comparingDouble(cost).thenComparing(Comparator.comparingDouble(quality).reversed()));
        List<T> front = new ArrayList<>();
        double best = Double.NEGATIVE_INFINITY;
        for (T p : sorted) {
            double q = quality.applyAsDouble(p);
            if (q > best) {
                front.add(p);
                best = q;
            }
        }
        return front;
    }

    /**
     * Linear interpolation of a curve's cost at a given quality, from its Pareto front; NaN when the
     * quality lies outside the front's range.
     */
    public static <T> double costAt(List<T> front, ToDoubleFunction<T> cost, ToDoubleFunction<T> quality,
                                    double target) {
        for (int i = 0; i + 1 < front.size(); i++) {
            double q0 = quality.applyAsDouble(front.get(i));
            double q1 = quality.applyAsDouble(front.get(i + 1));
            if (target >= q0 && target <= q1) {
                double c0 = cost.applyAsDouble(front.get(i));
                double c1 = cost.applyAsDouble(front.get(i + 1));
                if (!Double.isFinite(q1)) {
                    return c1;
                }
                return q1 == q0 ? c0 : c0 + (c1 - c0) * (target - q0) / (q1 - q0);
            }
        }
        if (!front.isEmpty() && quality.applyAsDouble(front.get(0)) >= target) {
            return cost.applyAsDouble(front.get(0));
        }
        return Double.NaN;
    }
}
