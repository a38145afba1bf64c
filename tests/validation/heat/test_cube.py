"""VALIDATION.md H1, 3D cube N = 20: relative L2 error of theta at Fo = 0.05 <= 2%."""
import sys

from heatcases import cleanup, run_block


def main():
    err, case = run_block("heatTransfer/freeSurfaceCube", 20)
    passed = err <= 0.02
    print("cube N = 20  rel L2(theta) = %.4f%%  threshold 2%%  %s" % (100 * err, "ok" if passed else "FAIL"))
    cleanup(case)
    return 0 if passed else 1


if __name__ == "__main__":
    sys.exit(main())
