package org.lass.bench;

import java.util.List;
import java.util.Optional;

/**
 * The project's yardstick, for one image: a render placed on Sunflow's rule's own front, a sweep of
 * {@code -contrast} thresholds. Points the sweep dominates (as many samples or more for no higher PSNR)
 * leave the front, as {@link Pareto#front} leaves them; the rule's samples (and any other cost, e.g.
 * its time) at a PSNR are interpolated between the two front points that bracket it, linearly in the
 * logarithm of the cost against PSNR (PSNR is already a logarithm of the error: log-log). A PSNR
 * outside the front has no value: it is said, never extrapolated.
 */
public final class EqualPsnr {
    private EqualPsnr() {
    }

    /** One render of the rule's sweep: its contrast, its PSNR against the reference, its samples per pixel. */
    public record Point(float contrast, double psnr, double samplesPerPixel) {
    }

    /**
     * Where a PSNR falls on the front: between {@code low} and {@code high} (low's PSNR at most
     * high's), {@code fraction} of the way from low to high in PSNR.
     */
    public record Bracket(Point low, Point high, double fraction) {
        public Bracket {
            if (!(fraction >= 0 && fraction <= 1)) {
                throw new IllegalArgumentException("a bracket's fraction lies in [0, 1], got " + fraction);
            }
        }

        /** The rule's samples per pixel at the bracketed PSNR. */
        public double samplesPerPixel() {
            return interpolate(low.samplesPerPixel(), high.samplesPerPixel());
        }

        /**
         * A cost measured at both ends of the bracket (e.g. each end's wall time), at the bracketed
         * PSNR: log-linear, so a cost that doubles per decibel doubles per decibel in between too.
         */
        public double interpolate(double atLow, double atHigh) {
            if (!(atLow > 0) || !(atHigh > 0)) {
                throw new IllegalArgumentException("costs interpolated in log must be positive, got " + atLow + " and "
                    + atHigh);
            }
            return Math.exp(Math.log(atLow) + fraction * (Math.log(atHigh) - Math.log(atLow)));
        }

        /** The bracket's contrasts, e.g. {@code "0.1-0.07"} (the lower PSNR's first). */
        public String contrasts() {
            return low.contrast() + "-" + high.contrast();
        }
    }

    /** The sweep's points that no other beats on both samples (fewer) and PSNR (higher), by rising PSNR. */
    public static List<Point> front(List<Point> sweep) {
        return Pareto.front(sweep, Point::samplesPerPixel, Point::psnr);
    }

    /**
     * Where {@code psnr} lies on the front of {@code sweep}; empty when it lies below the front's
     * lowest PSNR or above its highest (or is not a number). A PSNR equal to a front point's is
     * bracketed by that point (fraction 0 or 1).
     */
    public static Optional<Bracket> at(List<Point> sweep, double psnr) {
        List<Point> front = front(sweep);
        for (int i = 0; i + 1 < front.size(); i++) {
            Point low = front.get(i);
            Point high = front.get(i + 1);
            if (psnr >= low.psnr() && psnr <= high.psnr()) {
                double span = high.psnr() - low.psnr();
                return Optional.of(new Bracket(low, high, span > 0 ? (psnr - low.psnr()) / span : 0));
            }
        }
        if (front.size() == 1 && front.get(0).psnr() == psnr) {
            return Optional.of(new Bracket(front.get(0), front.get(0), 0));
        }
        return Optional.empty();
    }
}
