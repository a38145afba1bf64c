"""VALIDATION.md H1, 2D square with particle positions jittered by uniform +-5% dx:
relative L2 error of theta at Fo = 0.05 <= 1.5% (N = 40) and 0.6% (N = 80)."""
import sys

from heatcases import cleanup, run_block

THRESHOLDS = {40: 0.015, 80: 0.006}


def main():
    ok = True
    for n, limit in THRESHOLDS.items():
        err, case = run_block("heatTransfer/freeSurfaceSquare", n, jitter=0.05, seed=1)
        passed = err <= limit
        ok &= passed
        print("N = %3d jitter 5%%  rel L2(theta) = %.4f%%  threshold %.2f%%  %s"
              % (n, 100 * err, 100 * limit, "ok" if passed else "FAIL"))
        cleanup(case)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
