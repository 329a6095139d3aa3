package org.lass.model;

import static org.lass.model.GeneratedJava.literal;

import java.lang.reflect.Field;
import weka.classifiers.trees.J48;
import weka.classifiers.trees.j48.BinC45Split;
import weka.classifiers.trees.j48.C45Split;
import weka.classifiers.trees.j48.ClassifierSplitModel;
import weka.classifiers.trees.j48.ClassifierTree;
import weka.classifiers.trees.j48.NoSplit;
import weka.core.DenseInstance;
import weka.core.Instance;
import weka.core.Instances;

/**
 * A J48 tree compiled to bytecode with Janino: nested {@code if (f[i] <= split)} tests ending in
 * the leaf's probability of "refine". The constants are taken from Weka's own tree and computed
 * by Weka's own methods, so the probability equals {@code J48.distributionForInstance(..)[yes]}
 * bit for bit (including J48's handling of empty branches and its Laplace option). Features are
 * finite, so the missing-value path of J48 is not compiled.
 *
 * <p>The compiled code is a static, allocation-free function of its argument: a backend is
 * stateless and reentrant, and {@link #copyForThread()} returns {@code this}. Large trees are
 * split into several methods to stay inside the JVM's method size limit.
 */
public final class CompiledJ48Backend extends CompiledBackend {
    /** What the generated class implements; public so the generated class can see it. */
    public interface CompiledTree {
        double probabilityOfRefine(double[] features);
    }

    private static final String CLASS_NAME = "LassCompiledJ48";

    private final CompiledTree tree;

    private CompiledJ48Backend(CompiledTree tree, String source, int featureCount, int treeNodes) {
        super(source, featureCount, treeNodes);
        this.tree = tree;
    }

    /**
     * Compiles a trained J48 whose header is a lass header (numeric features, class {no,yes} last).
     *
     * @throws IllegalArgumentException when the tree uses something the compiler does not handle
     *     (nominal splits), with the reason
     */
    public static CompiledJ48Backend compile(J48 j48, Instances header) {
        return compile(j48, header, GeneratedJava.NODES_PER_METHOD);
    }

    /** As {@link #compile(J48, Instances)} with a given method size (tests exercise the splitting with small ones). */
    static CompiledJ48Backend compile(J48 j48, Instances header, int nodesPerMethod) {
        WekaSchema.requireClassLast(header);
        int yes = WekaSchema.yesIndex(header);
        Generator g = new Generator(header, yes, j48.getUseLaplace(), nodesPerMethod);
        String source = g.generate(root(j48));
        try {
            Class<?> c = GeneratedJava.compile(source, CLASS_NAME);
            CompiledTree tree = (CompiledTree) c.getDeclaredConstructor().newInstance();
            return new CompiledJ48Backend(tree, source, header.numAttributes() - 1, g.nodes);
        } catch (Exception e) {
            throw new IllegalStateException("cannot compile the J48 tree (" + g.nodes + " nodes) with Janino: " + e, e);
        }
    }

    @Override
    public double probabilityOfRefine(double[] features) {
        return tree.probabilityOfRefine(features);
    }

    @Override
    public String describe() {
        return "compiled J48 (" + treeNodes() + " nodes)";
    }

    /** J48 keeps its tree in a protected field with no getter; read it reflectively. */
    private static ClassifierTree root(J48 j48) {
        try {
            Field f = J48.class.getDeclaredField("m_root");
            f.setAccessible(true);
            ClassifierTree root = (ClassifierTree) f.get(j48);
            if (root == null) {
                throw new IllegalArgumentException("J48 has not been trained (no tree)");
            }
            return root;
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException("cannot read the J48 tree of this Weka version: " + e, e);
        }
    }

    private static boolean isEmpty(ClassifierTree node) {
        try {
            Field f = ClassifierTree.class.getDeclaredField("m_isEmpty");
            f.setAccessible(true);
            return f.getBoolean(node);
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException("cannot read the J48 tree of this Weka version: " + e, e);
        }
    }

    /** Writes the tree as Java source, one method per chunk of the tree. */
    private static final class Generator {
        private final int yes;
        private final boolean laplace;
        private final Instance probe;
        private final StringBuilder methods = new StringBuilder();
        private final TreeMethods<ClassifierTree> treeMethods;
        int nodes;

        Generator(Instances header, int yes, boolean laplace, int nodesPerMethod) {
            this.yes = yes;
            this.treeMethods = new TreeMethods<>(methods, "double", "n", nodesPerMethod);
            this.laplace = laplace;
            // Any non-missing instance: leaf probabilities do not depend on it.
            this.probe = new DenseInstance(1.0, new double[header.numAttributes()]);
            this.probe.setDataset(header);
        }

        String generate(ClassifierTree root) {
            treeMethods.write(root, null, start -> emit(start, 2, methods));
            return "public final class " + CLASS_NAME + " implements " + CompiledTree.class.getCanonicalName() + " {\n"
                + "  public double probabilityOfRefine(double[] f) {\n    return n0(f);\n  }\n"
                + methods + "}\n";
        }

        private void emit(ClassifierTree node, int depth, StringBuilder out) {
            String pad = "  ".repeat(depth);
            if (node.isLeaf()) {
                nodes++;
                ClassifierSplitModel leaf = node.getLocalModel();
                if (!(leaf instanceof NoSplit)) {
                    throw new IllegalArgumentException("unexpected J48 leaf model " + leaf.getClass().getName());
                }
                out.append(pad).append("return ").append(literal(leafProbability(leaf))).append(";\n");
                return;
            }
            if (treeMethods.cut(node, depth, pad, out)) {
                return;
            }
            nodes++;
            ClassifierSplitModel split = node.getLocalModel();
            int attribute;
            double splitPoint;
            if (split instanceof C45Split c) {
                attribute = c.attIndex();
                splitPoint = c.splitPoint();
            } else if (split instanceof BinC45Split b) {
                attribute = b.attIndex();
                splitPoint = b.splitPoint();
            } else {
                throw new IllegalArgumentException("unsupported J48 split model " + split.getClass().getName());
            }
            if (!probe.attribute(attribute).isNumeric() || split.numSubsets() != 2) {
                throw new IllegalArgumentException("J48 splits on non-numeric attribute '"
                    + probe.attribute(attribute).name() + "'");
            }
            ClassifierTree[] sons = node.getSons();
            out.append(pad).append("if (f[").append(attribute).append("] <= ").append(literal(splitPoint)).append(") {\n");
            branch(node, split, sons, 0, depth, out);
            out.append(pad).append("} else {\n");
            branch(node, split, sons, 1, depth, out);
            out.append(pad).append("}\n");
        }

        /** A branch to an empty son takes the parent's distribution for that branch, as J48 does. */
        private void branch(ClassifierTree node, ClassifierSplitModel split, ClassifierTree[] sons, int index,
                            int depth, StringBuilder out) {
            if (isEmpty(sons[index])) {
                nodes++;
                double p;
                try {
                    p = laplace ? split.classProbLaplace(yes, probe, index) : split.classProb(yes, probe, index);
                } catch (Exception e) {
                    throw new IllegalStateException("cannot read J48 branch distribution: " + e, e);
                }
                out.append("  ".repeat(depth + 1)).append("return ").append(literal(p)).append(";\n");
            } else {
                emit(sons[index], depth + 1, out);
            }
        }

        private double leafProbability(ClassifierSplitModel leaf) {
            try {
                return laplace ? leaf.classProbLaplace(yes, probe, -1) : leaf.classProb(yes, probe, -1);
            } catch (Exception e) {
                throw new IllegalStateException("cannot read J48 leaf distribution: " + e, e);
            }
        }
    }
}
