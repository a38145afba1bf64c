"""VALIDATION.md H3, Robin heating in the lumped limit: the fitted time constant within 3%
of rho C R/(2 hConv) for the disc at R/dx = 20 and within 4% of rho C R/(3 hConv) for the
ball at R/dx = 15. Argument: 2 or 3 (the dimension)."""
import sys

from heatcases import cleanup, run_robin

CASES = {2: (20, 0.03), 3: (15, 0.04)}


def main():
    dim = int(sys.argv[1])
    r_by_dx, limit = CASES[dim]
    fit, tau, case = run_robin(dim, r_by_dx)
    err = abs(fit / tau - 1)
    passed = err <= limit
    print("%dD R/dx = %d  tau fitted %.6g  exact %.6g  error %.3f%%  threshold %.0f%%  %s"
          % (dim, r_by_dx, fit, tau, 100 * err, 100 * limit, "ok" if passed else "FAIL"))
    cleanup(case)
    return 0 if passed else 1


if __name__ == "__main__":
    sys.exit(main())
