package org.lass.model;

import java.lang.reflect.Field;
import java.util.ArrayList;
import java.util.List;
import org.lass.features.FeatureSchema;
import weka.classifiers.Classifier;
import weka.classifiers.meta.AdditiveRegression;
import weka.classifiers.meta.Bagging;
import weka.classifiers.trees.REPTree;
import weka.classifiers.trees.RandomForest;
import weka.classifiers.trees.RandomTree;
import weka.core.Instances;
import weka.core.Utils;

/**
 * Reads Weka's REPTree, RandomForest (RandomTrees) and AdditiveRegression (over REPTrees) into
 * plain binary trees with the numbers Weka's own prediction code returns at each leaf, for
 * {@link CompiledTreesBackend}. Weka keeps these trees in protected fields without getters, so
 * they are read reflectively; a Weka version that renames them fails here, loudly.
 *
 * <p>What each leaf holds is what Weka's {@code Tree.distributionForInstance} returns when it
 * arrives there with a non-missing value: REPTree returns the node's class probabilities (the
 * mean, for a numeric class), and a leaf without them (no training instances) hands the question
 * to the nearest ancestor that has them; RandomTree returns the normalised class distribution
 * (a numeric class: its mean unnormalised), an empty leaf either nothing (again the nearest
 * ancestor answers) or, with {@code -U}, zeros (a missing value for a numeric class).
 */
final class WekaTrees {
    private WekaTrees() {
    }

    /** A tree node: a numeric split or a leaf. */
    sealed interface Node permits Split, Leaf {
    }

    /** Instances with {@code value < splitPoint} go {@code below}, all others {@code atOrAbove}. */
    record Split(int attribute, double splitPoint, Node below, Node atOrAbove) implements Node {
    }

    /** What a query ending here returns: one value (P(yes), or a score) or, for forests of class trees, P(no) and P(yes). */
    record Leaf(double[] values) implements Node {
    }

    enum Kind {
        REPTREE("REPTree"), FOREST("RandomForest"), ADDITIVE("AdditiveRegression");

        private final String wekaName;

        Kind(String wekaName) {
            this.wekaName = wekaName;
        }

        String wekaName() {
            return wekaName;
        }
    }

    /**
     * @param score whether the class is numeric (the label score)
     * @param initial AdditiveRegression's initial prediction (else 0)
     * @param shrinkage AdditiveRegression's shrinkage (else 0)
     */
    record Model(Kind kind, boolean score, List<Node> trees, double initial, double shrinkage) {
    }

    static Model read(Classifier c, Instances header) {
        boolean score = header.classAttribute().isNumeric();
        int yes = -1;
        if (!score) {
            yes = header.classAttribute().indexOfValue(FeatureSchema.CLASS_YES);
            if (yes < 0 || header.numClasses() != 2) {
                throw new IllegalArgumentException("class attribute must be {no,yes}");
            }
        }
        if (c instanceof REPTree rep) {
            return new Model(Kind.REPTREE, score, List.of(repTree(rep, header, score, yes)), 0, 0);
        }
        if (c instanceof RandomForest forest) {
            boolean numeric = (Boolean) get(Bagging.class, "m_Numeric", forest);
            if (numeric != score) {
                throw new IllegalArgumentException("RandomForest was trained on a " + (numeric ? "numeric" : "nominal")
                    + " class, the header's is " + (score ? "numeric" : "nominal"));
            }
            Classifier[] members = (Classifier[]) get(weka.classifiers.IteratedSingleClassifierEnhancer.class,
                "m_Classifiers", forest);
            int iterations = (Integer) get(weka.classifiers.IteratedSingleClassifierEnhancer.class, "m_NumIterations", forest);
            if (members == null || members.length < iterations) {
                throw new IllegalArgumentException("RandomForest has not been trained");
            }
            List<Node> trees = new ArrayList<>();
            for (int i = 0; i < iterations; i++) {
                if (!(members[i] instanceof RandomTree tree)) {
                    throw new IllegalArgumentException("RandomForest member " + i + " is a "
                        + members[i].getClass().getName() + ", not a RandomTree");
                }
                trees.add(randomTree(tree, header, score));
            }
            return new Model(Kind.FOREST, score, trees, 0, 0);
        }
        if (c instanceof AdditiveRegression additive) {
            if (!score) {
                throw new IllegalArgumentException("AdditiveRegression needs a numeric class");
            }
            double initial = (Double) get(AdditiveRegression.class, "m_InitialPrediction", additive);
            boolean suitable = (Boolean) get(AdditiveRegression.class, "m_SuitableData", additive);
            List<Node> trees = new ArrayList<>();
            if (suitable) {
                @SuppressWarnings("unchecked")
                List<Classifier> members = (List<Classifier>) get(AdditiveRegression.class, "m_Classifiers", additive);
                for (int i = 0; i < members.size(); i++) {
                    if (!(members.get(i) instanceof REPTree rep)) {
                        throw new IllegalArgumentException("AdditiveRegression member " + i + " is a "
                            + members.get(i).getClass().getName() + ", only REPTree members are compiled");
                    }
                    Node tree = repTree(rep, header, true, -1);
                    if (hasNaNLeaf(tree)) {
                        throw new IllegalArgumentException("AdditiveRegression member " + i + " predicts a missing value");
                    }
                    trees.add(tree);
                }
            }
            if (trees.isEmpty()) {
                // No usable data at training: Weka returns the initial prediction; a tree of one leaf does too.
                trees.add(new Leaf(new double[] {0.0}));
            }
            return new Model(Kind.ADDITIVE, true, trees, initial, additive.getShrinkage());
        }
        throw new IllegalArgumentException("cannot compile " + c.getClass().getName());
    }

    private static boolean hasNaNLeaf(Node n) {
        if (n instanceof Leaf leaf) {
            return Double.isNaN(leaf.values()[0]);
        }
        Split s = (Split) n;
        return hasNaNLeaf(s.below()) || hasNaNLeaf(s.atOrAbove());
    }

    // ---------------------------------------------------------------- REPTree

    private static Node repTree(REPTree rep, Instances header, boolean score, int yes) {
        if (get(REPTree.class, "m_zeroR", rep) != null) {
            throw new IllegalArgumentException("REPTree fell back to ZeroR (no attributes)");
        }
        Object root = get(REPTree.class, "m_Tree", rep);
        if (root == null) {
            throw new IllegalArgumentException("REPTree has not been trained (no tree)");
        }
        return repNode(root, null, header, score, yes);
    }

    /** @param inherited class probabilities of the nearest ancestor that has them (answers for an empty leaf) */
    private static Node repNode(Object node, double[] inherited, Instances header, boolean score, int yes) {
        Class<?> type = node.getClass();
        int attribute = (Integer) get(type, "m_Attribute", node);
        double[] probs = (double[]) get(type, "m_ClassProbs", node);
        double[] answer = probs != null ? probs : inherited;
        if (attribute == -1) {
            if (answer == null) {
                throw new IllegalArgumentException("REPTree leaf without class probabilities and no ancestor that has them");
            }
            return new Leaf(new double[] {score ? answer[0] : answer[yes]});
        }
        checkNumericSplit(header, attribute, "REPTree");
        Object[] successors = (Object[]) get(type, "m_Successors", node);
        if (successors == null || successors.length != 2) {
            throw new IllegalArgumentException("REPTree numeric split without two successors");
        }
        double split = (Double) get(type, "m_SplitPoint", node);
        return new Split(attribute, split, repNode(successors[0], answer, header, score, yes),
            repNode(successors[1], answer, header, score, yes));
    }

    // ---------------------------------------------------------------- RandomTree

    private static Node randomTree(RandomTree tree, Instances header, boolean score) {
        if (get(RandomTree.class, "m_zeroR", tree) != null) {
            throw new IllegalArgumentException("RandomTree fell back to ZeroR");
        }
        Object root = get(RandomTree.class, "m_Tree", tree);
        if (root == null) {
            throw new IllegalArgumentException("RandomTree has not been trained (no tree)");
        }
        return randomNode(root, null, header, score, tree.getAllowUnclassifiedInstances());
    }

    /** What RandomTree's Tree returns when it stops at this node, or {@code null} (its parent then answers). */
    private static double[] randomAnswer(Object node, boolean score, boolean allowUnclassified) {
        double[] dist = (double[]) get(node.getClass(), "m_ClassDistribution", node);
        if (dist == null) {
            if (!allowUnclassified) {
                return null;
            }
            double[] empty = new double[score ? 1 : 2];
            if (score) {
                empty[0] = Utils.missingValue();
            }
            return empty;
        }
        double[] copy = dist.clone();
        if (!score) {
            try {
                Utils.normalize(copy);
            } catch (IllegalArgumentException e) {
                // Weka would throw at query time too; leave such a model to Weka.
                throw new IllegalArgumentException("RandomTree leaf distribution cannot be normalised: " + e.getMessage());
            }
        }
        return copy;
    }

    private static Node randomNode(Object node, double[] inherited, Instances header, boolean score,
                                   boolean allowUnclassified) {
        Class<?> type = node.getClass();
        int attribute = (Integer) get(type, "m_Attribute", node);
        double[] own = randomAnswer(node, score, allowUnclassified);
        double[] answer = own != null ? own : inherited;
        if (attribute == -1) {
            if (answer == null) {
                throw new IllegalArgumentException("RandomTree leaf without a distribution and no ancestor that has one");
            }
            return new Leaf(score ? new double[] {answer[0]} : new double[] {answer[0], answer[1]});
        }
        checkNumericSplit(header, attribute, "RandomTree");
        Object[] successors = (Object[]) get(type, "m_Successors", node);
        if (successors == null || successors.length != 2) {
            throw new IllegalArgumentException("RandomTree numeric split without two successors");
        }
        double split = (Double) get(type, "m_SplitPoint", node);
        return new Split(attribute, split, randomNode(successors[0], answer, header, score, allowUnclassified),
            randomNode(successors[1], answer, header, score, allowUnclassified));
    }

    private static void checkNumericSplit(Instances header, int attribute, String what) {
        if (attribute < 0 || attribute >= header.numAttributes() - 1 || !header.attribute(attribute).isNumeric()) {
            throw new IllegalArgumentException(what + " splits on attribute " + attribute
                + (attribute >= 0 && attribute < header.numAttributes() ? " ('" + header.attribute(attribute).name() + "')" : "")
                + ", which is not a numeric feature");
        }
    }

    // ---------------------------------------------------------------- counting

    /** Nodes (internal and leaves) of a tree. */
    static int countNodes(Node n) {
        if (n instanceof Leaf) {
            return 1;
        }
        Split s = (Split) n;
        return 1 + countNodes(s.below()) + countNodes(s.atOrAbove());
    }

    private static Object get(Class<?> owner, String field, Object target) {
        try {
            Field f = owner.getDeclaredField(field);
            f.setAccessible(true);
            return f.get(target);
        } catch (ReflectiveOperationException | RuntimeException e) {
            throw new IllegalStateException("cannot read " + owner.getSimpleName() + "." + field + " of this Weka version ("
                + weka.core.Version.VERSION + "): " + e, e);
        }
    }
}
