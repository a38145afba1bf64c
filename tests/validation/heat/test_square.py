"""VALIDATION.md H1, 2D square on a lattice: relative L2 error of theta at Fo = 0.05 for
N = 20, 40, 80 (<= 1.5%, 0.75%, 0.4%) and the observed order (>= 0.9) at dt = 0.1 of the
explicit (Gershgorin) limit."""
import sys

from heatcases import cleanup, observed_order, run_block

THRESHOLDS = {20: 0.015, 40: 0.0075, 80: 0.004}


def main():
    ns, errors, ok = [], [], True
    for n, limit in THRESHOLDS.items():
        err, case = run_block("heatTransfer/freeSurfaceSquare", n)
        passed = err <= limit
        ok &= passed
        print("N = %3d  rel L2(theta) = %.4f%%  threshold %.2f%%  %s" % (n, 100 * err, 100 * limit, "ok" if passed else "FAIL"))
        ns.append(n)
        errors.append(err)
        cleanup(case)
    order = observed_order(ns, errors)
    print("observed order %.3f (threshold >= 0.9; the paper claims 2)" % order)
    ok &= order >= 0.9
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
