package org.lass.model;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.function.Consumer;

/**
 * Cuts generated tree code into {@code private static} methods, as both compiled back ends do: a
 * tree's code starts in one method; a subtree met after {@code nodesPerMethod} nodes of that method,
 * or at {@link #DEPTH_PER_METHOD} nested ifs, is written as {@code return PREFIX<id>(f);} and gets a
 * method of its own, written after the current one. Method ids count every method written, the
 * first ones included.
 *
 * @param <N> the generator's tree node type
 */
final class TreeMethods<N> {
    /** Nesting depth of ifs in one method before the rest goes into further methods. */
    static final int DEPTH_PER_METHOD = 48;

    private final StringBuilder methods;
    private final String returnType;
    private final String prefix;
    private final int nodesPerMethod;
    private final Deque<N> pending = new ArrayDeque<>();
    private int methodCount;
    private int nodesInMethod;

    /**
     * @param methods where the methods are appended
     * @param returnType the generated methods' return type ({@code double}, {@code int})
     * @param prefix the name of a cut-off method before its id
     * @param nodesPerMethod internal nodes in one method before the rest is cut off
     */
    TreeMethods(StringBuilder methods, String returnType, String prefix, int nodesPerMethod) {
        this.methods = methods;
        this.returnType = returnType;
        this.prefix = prefix;
        this.nodesPerMethod = nodesPerMethod;
    }

    /**
     * Writes the methods of the tree at {@code root}: the first named {@code firstName} ({@code null}:
     * the prefix and its id), the cut-off ones after it. {@code body} writes one method's statements
     * (at depth 2) for the node it is given, calling {@link #cut} before each internal node.
     */
    void write(N root, String firstName, Consumer<N> body) {
        pending.add(root);
        String name = firstName;
        while (!pending.isEmpty()) {
            N start = pending.poll();
            int id = methodCount++;
            nodesInMethod = 0;
            methods.append("  private static ").append(returnType).append(' ')
                .append(name == null ? prefix + id : name).append("(double[] f) {\n");
            name = null;
            body.accept(start);
            methods.append("  }\n");
        }
    }

    /**
     * Whether the internal node at {@code depth} starts a method of its own: if so the call to it is
     * written to {@code out} (indented by {@code pad}) and the node is queued; if not it counts as one
     * node of the current method.
     */
    boolean cut(N node, int depth, String pad, StringBuilder out) {
        if (nodesInMethod >= nodesPerMethod || depth >= DEPTH_PER_METHOD) {
            pending.add(node);
            out.append(pad).append("return ").append(prefix).append(methodCount + pending.size() - 1).append("(f);\n");
            return true;
        }
        nodesInMethod++;
        return false;
    }
}
