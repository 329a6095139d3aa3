package org.lass.model;

import static org.lass.model.GeneratedJava.literal;

import java.util.ArrayList;
import java.util.List;
import weka.classifiers.Classifier;
import weka.classifiers.meta.AdditiveRegression;
import weka.classifiers.trees.REPTree;
import weka.classifiers.trees.RandomForest;
import weka.core.Instances;

/**
 * REPTree, RandomForest and AdditiveRegression-over-REPTree models compiled to bytecode with
 * Janino. Each tree becomes nested {@code if (f[i] < split)} tests (REPTree and RandomTree send
 * {@code value < split} left, everything else right) ending in the index of its leaf; the leaf
 * values are Weka's own numbers ({@link WekaTrees} reads them), and the trees are combined in
 * Weka's own arithmetic order, so the result equals Weka's bit for bit:
 * <ul>
 * <li>REPTree: class models {@code distributionForInstance[yes]}, score models {@code classifyInstance};</li>
 * <li>RandomForest (Bagging over RandomTrees): class models sum each tree's distribution per
 *     class in tree order and divide by the sum (unless Weka's {@code Utils.eq(sum, 0)}); score
 *     models average the trees' predictions that are not missing;</li>
 * <li>AdditiveRegression: {@code p = initial; p = p + tree_i * shrinkage} in tree order.</li>
 * </ul>
 * Features are finite, so Weka's missing-value path (fractional instances down every branch) is
 * not compiled. Score models' {@link #probabilityOfRefine} raises a negative prediction to 0, as
 * {@link WekaBackend} does; {@link #predict} is the raw value.
 *
 * <p>The compiled code is a function of its argument and of final arrays: the backend is
 * reentrant, allocates nothing per query, and {@link #copyForThread()} returns {@code this}. Trees
 * are cut into methods of at most {@value #NODES_PER_METHOD} nodes so HotSpot JIT-compiles them.
 */
public final class CompiledTreesBackend extends CompiledBackend {
    /** What the generated class implements; public so the generated class can see it. */
    public interface CompiledModel {
        double predict(double[] features);
    }

    private static final String CLASS_NAME = "LassCompiledTrees";
    /** Tree nodes per generated method; see {@link GeneratedJava#NODES_PER_METHOD} for why 200. */
    static final int NODES_PER_METHOD = GeneratedJava.NODES_PER_METHOD;
    /** Trees combined inline in one method; more go into group methods (8000-byte JIT limit). */
    private static final int TREES_PER_METHOD = 100;

    private final CompiledModel model;
    private final WekaTrees.Model trees;

    private CompiledTreesBackend(CompiledModel model, String source, WekaTrees.Model trees, int featureCount, int nodes) {
        super(source, featureCount, nodes);
        this.model = model;
        this.trees = trees;
    }

    /** True for the model kinds this compiler reads (it may still refuse an unusual structure). */
    public static boolean handles(Classifier c) {
        return c instanceof REPTree || c instanceof RandomForest || c instanceof AdditiveRegression;
    }

    /**
     * Compiles a trained REPTree, RandomForest or AdditiveRegression over REPTrees whose header is
     * a lass header (numeric features, target last).
     *
     * @throws IllegalArgumentException for another classifier or a structure the compiler does not
     *     reproduce (nominal splits, ZeroR fallbacks, other base learners), with the reason
     */
    public static CompiledTreesBackend compile(Classifier classifier, Instances header) {
        return compile(classifier, header, NODES_PER_METHOD, TREES_PER_METHOD);
    }

    /** As {@link #compile(Classifier, Instances)} with given method sizes (tests exercise the splitting with small ones). */
    static CompiledTreesBackend compile(Classifier classifier, Instances header, int nodesPerMethod, int treesPerMethod) {
        WekaSchema.requireClassLast(header);
        WekaTrees.Model trees = WekaTrees.read(classifier, header);
        Generator g = new Generator(trees, nodesPerMethod, treesPerMethod);
        String source = g.generate();
        try {
            Class<?> c = GeneratedJava.compile(source, CLASS_NAME);
            CompiledModel model = (CompiledModel) c.getDeclaredConstructor(double[].class, double[].class)
                .newInstance(g.values0(), g.values1());
            return new CompiledTreesBackend(model, source, trees, header.numAttributes() - 1, g.nodes);
        } catch (Exception e) {
            throw new IllegalStateException("cannot compile the " + trees.kind().wekaName() + " (" + g.nodes
                + " nodes) with Janino: " + e, e);
        }
    }

    /**
     * The model's own output: P(yes) for a class model, the predicted score (possibly negative
     * for AdditiveRegression) for a score model; equal to Weka's bit for bit.
     */
    public double predict(double[] features) {
        return model.predict(features);
    }

    @Override
    public double probabilityOfRefine(double[] features) {
        double v = model.predict(features);
        return trees.score() ? Math.max(0.0, v) : v;
    }

    @Override
    public boolean predictsScore() {
        return trees.score();
    }

    /** Number of trees compiled. */
    public int treeCount() {
        return trees.trees().size();
    }

    @Override
    public String describe() {
        return "compiled " + trees.kind().wekaName() + (trees.score() ? " score" : "") + " ("
            + (treeCount() == 1 ? "" : treeCount() + " trees, ") + treeNodes() + " nodes)";
    }

    /** Writes the model as Java source: one method per chunk of each tree, then the combination. */
    private static final class Generator {
        private final WekaTrees.Model model;
        private final int treesPerMethod;
        private final StringBuilder methods = new StringBuilder();
        private final TreeMethods<WekaTrees.Node> treeMethods;
        private final List<Double> leaf0 = new ArrayList<>();
        private final List<Double> leaf1 = new ArrayList<>();
        private final List<Boolean> treeHasMissingLeaf = new ArrayList<>();
        private boolean missingLeafSeen;
        int nodes;

        Generator(WekaTrees.Model model, int nodesPerMethod, int treesPerMethod) {
            this.model = model;
            this.treeMethods = new TreeMethods<>(methods, "int", "m", nodesPerMethod);
            this.treesPerMethod = treesPerMethod;
        }

        double[] values0() {
            return toArray(leaf0);
        }

        double[] values1() {
            return toArray(leaf1);
        }

        private static double[] toArray(List<Double> list) {
            double[] a = new double[list.size()];
            for (int i = 0; i < a.length; i++) {
                a[i] = list.get(i);
            }
            return a;
        }

        String generate() {
            List<WekaTrees.Node> trees = model.trees();
            for (int t = 0; t < trees.size(); t++) {
                missingLeafSeen = false;
                treeMethods.write(trees.get(t), "t" + t, start -> emit(start, 2, methods));
                treeHasMissingLeaf.add(missingLeafSeen);
            }
            StringBuilder predict = new StringBuilder();
            combine(predict);
            return "public final class " + CLASS_NAME + " implements " + CompiledModel.class.getCanonicalName() + " {\n"
                + "  private final double[] v0;\n  private final double[] v1;\n"
                + "  public " + CLASS_NAME + "(double[] v0, double[] v1) {\n    this.v0 = v0;\n    this.v1 = v1;\n  }\n"
                + predict + methods + "}\n";
        }

        /** Method names of the chunks of tree t start with "t"; continuation chunks are "m<id>". */
        private void emit(WekaTrees.Node node, int depth, StringBuilder out) {
            String pad = "  ".repeat(depth);
            if (node instanceof WekaTrees.Leaf leaf) {
                nodes++;
                int index = leaf0.size();
                leaf0.add(leaf.values()[0]);
                leaf1.add(leaf.values().length > 1 ? leaf.values()[1] : 0.0);
                if (Double.isNaN(leaf.values()[0])) {
                    missingLeafSeen = true;
                }
                out.append(pad).append("return ").append(index).append(";\n");
                return;
            }
            if (treeMethods.cut(node, depth, pad, out)) {
                return;
            }
            WekaTrees.Split split = (WekaTrees.Split) node;
            nodes++;
            out.append(pad).append("if (f[").append(split.attribute()).append("] < ").append(literal(split.splitPoint()))
                .append(") {\n");
            emit(split.below(), depth + 1, out);
            out.append(pad).append("} else {\n");
            emit(split.atOrAbove(), depth + 1, out);
            out.append(pad).append("}\n");
        }

        /** The predict method: Weka's combination of the trees, in Weka's order of operations. */
        private void combine(StringBuilder out) {
            int n = model.trees().size();
            out.append("  public double predict(double[] f) {\n");
            switch (model.kind()) {
                case REPTREE -> out.append("    return v0[t0(f)];\n");
                case ADDITIVE -> {
                    // AdditiveRegression.classifyInstance: pred = initial; pred = pred + tree * shrinkage.
                    out.append("    double p = ").append(literal(model.initial())).append(";\n");
                    accumulate(out, n, "p", t -> "p = p + v0[t" + t + "(f)] * " + literal(model.shrinkage()) + ";");
                    out.append("    return p;\n");
                }
                case FOREST -> {
                    if (model.score()) {
                        // Bagging, numeric class: sum of the predictions that are not missing, divided by their count.
                        out.append("    double s = 0.0;\n");
                        boolean anyMissing = treeHasMissingLeaf.contains(true);
                        accumulate(out, n, "s", t -> treeHasMissingLeaf.get(t)
                            ? "{ double v = v0[t" + t + "(f)]; if (!Double.isNaN(v)) { s = s + v; } }"
                            : "s = s + v0[t" + t + "(f)];");
                        if (anyMissing) {
                            out.append("    double c = 0.0;\n");
                            accumulate(out, n, "c", t -> treeHasMissingLeaf.get(t)
                                ? "if (!Double.isNaN(v0[t" + t + "(f)])) { c = c + 1.0; }" : "c = c + 1.0;");
                            out.append("    return c == 0.0 ? Double.NaN : s / c;\n");
                        } else {
                            out.append("    return s / ").append(literal(n)).append(";\n");
                        }
                    } else {
                        // Bagging, nominal class: per-class sums in tree order, then Utils.normalize unless the sum is 0.
                        out.append("    double s0 = 0.0;\n    double s1 = 0.0;\n");
                        if (n <= treesPerMethod) {
                            for (int t = 0; t < n; t++) {
                                out.append("    { int i = t").append(t).append("(f); s0 = s0 + v0[i]; s1 = s1 + v1[i]; }\n");
                            }
                        } else {
                            accumulate(out, n, "s0", t -> "s0 = s0 + v0[t" + t + "(f)];");
                            accumulate(out, n, "s1", t -> "s1 = s1 + v1[t" + t + "(f)];");
                        }
                        out.append("    double sum = 0.0 + s0 + s1;\n");
                        out.append("    if (weka.core.Utils.eq(sum, 0.0)) {\n      return s1;\n    }\n");
                        out.append("    return s1 / sum;\n");
                    }
                }
                default -> throw new IllegalStateException("unexpected kind " + model.kind());
            }
            out.append("  }\n");
        }

        /**
         * Appends one statement per tree updating {@code variable}, inline when the trees are few,
         * else through group methods that take and return the running value (same order of operations).
         */
        private void accumulate(StringBuilder out, int trees, String variable, java.util.function.IntFunction<String> statement) {
            if (trees <= treesPerMethod) {
                for (int t = 0; t < trees; t++) {
                    out.append("    ").append(statement.apply(t)).append('\n');
                }
                return;
            }
            for (int from = 0; from < trees; from += treesPerMethod) {
                String name = "g" + variable + "_" + from;
                out.append("    ").append(variable).append(" = ").append(name).append("(f, ").append(variable).append(");\n");
                methods.append("  private double ").append(name).append("(double[] f, double ").append(variable).append(") {\n");
                for (int t = from; t < Math.min(trees, from + treesPerMethod); t++) {
                    methods.append("    ").append(statement.apply(t)).append('\n');
                }
                methods.append("    return ").append(variable).append(";\n  }\n");
            }
        }
    }
}
