package org.lass.grid;

/**
 * A square node of the refinement tree: side {@code step} subpixels with its corner at grid point
 * (x, y). Its level counts refinements from a pixel-sized node: level 0 is one pixel, level k has
 * side 2^(D-k) subpixels at depth D. Mutable and reused by the refiner so that deciding allocates
 * nothing.
 */
public final class Node {
    public SampleGrid grid;
    public int x;
    public int y;
    public int step;
    public int level;
    /** Sunflow's contrast threshold at this level (the base threshold doubled per level). */
    public float contrastThreshold;
    /**
     * Side of the coarsest nodes of the render, in subpixels: the spacing of the coarse grid that
     * a context-ordered refiner traces before any decision. 0 when unknown.
     */
    public int topStep;

    public Node set(SampleGrid grid, int x, int y, int step, int level, float contrastThreshold) {
        this.grid = grid;
        this.x = x;
        this.y = y;
        this.step = step;
        this.level = level;
        this.contrastThreshold = contrastThreshold;
        return this;
    }

    /** Sets the coarse grid spacing (see {@link #topStep}). */
    public Node topStep(int topStep) {
        this.topStep = topStep;
        return this;
    }

    public int corner00() {
        return grid.index(x, y);
    }

    /** The corner one step down in y (Sunflow's "01"). */
    public int corner01() {
        return grid.index(x, y + step);
    }

    /** The corner one step along x (Sunflow's "10"). */
    public int corner10() {
        return grid.index(x + step, y);
    }

    public int corner11() {
        return grid.index(x + step, y + step);
    }

    @Override
    public String toString() {
        return "Node(x=" + x + ", y=" + y + ", step=" + step + ", level=" + level + ")";
    }
}
