#!/usr/bin/python3
"""VALIDATION.md F4 (stability where explicit viscosity fails) and F2's low-Re variant, on
tutorials/flow/taylorGreen (periodic unit square, rho = U = L = 1, Re = 1/mu), quintic h = dx.

  explicit OPERATOR SPACING   Re = 0.01, `viscosity explicit`, viscousOperator OPERATOR:
      - with the default limits (adjustTimeStep yes: the Gershgorin limit binds) the run is
        stable (it ends, the kinetic energy never grows) and the log names `viscous` as binding;
      - bisection on a fixed dt (adjustTimeStep no, 400 steps, 4 halvings from
        [Gershgorin, 2 Gershgorin]) for the largest stable dt; the Gershgorin limit must lie
        below it;
      - at 1.5x the bracket's unstable end the run must stop: non-zero exit, a blow-up
        diagnosis on stderr that names the viscous limit as exceeded from step 1 on (cfl binds
        by then: the grown speeds), the log warning that the fixed
        deltaT exceeds the viscous stability limit, and every output written before the
        blow-up intact (finite fields, listed in the .pvd, finite .dat rows).
  implicit SPACING...         Re = 0.01, `viscosity implicit` (backward Euler): stable at 100x
      0.125 h^2 rho/mu; the kinetic-energy decay-rate error at 10x within 5% at the finest
      spacing given, and falling with resolution (b dt = 10 pi^2 h^2 at 10x: the time error of
      backward Euler shrinks with h^2).
  lowRe SPACING...            F2's low-Re variant: Re = 1, implicit at dt = 10x the explicit
      (Gershgorin) limit, decay rate within 2% at the finest spacing, falling with resolution.
"""
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import stabilitykit as sk  # noqa: E402
from stabilitykit import casekit  # noqa: E402

check = casekit.Checks()


def explicit(operator, spacing):
    case = sk.Case(100.0, "explicit", operator, "quintic", spacing)
    # 1. The default: the Gershgorin limit binds.
    r = case.run(0, adaptive=True, end_time=400 * case.nominal)
    gershgorin = sk.gershgorin_limit(r)
    check(r.stable(), "explicit %s at the default (Gershgorin) limit %.4g s = %.3f x 0.125 h^2 rho/mu: %d steps, "
          "stable (exit %d, energy %.3g -> %.3g)" % (operator, gershgorin, gershgorin / case.nominal, r.steps,
                                                     r.returncode, r.energy["kineticEnergy"][0],
                                                     r.energy["kineticEnergy"][-1]))
    check("(viscous" in r.stdout, "the log names the viscous limit as binding")
    # 2. Bisection on a fixed dt.
    lo, hi = gershgorin, 2 * gershgorin
    bracket_lo = case.run(400, lo)
    check(bracket_lo.stable(), "fixed dt = Gershgorin limit, 400 steps: stable")
    bracket_hi = case.run(400, hi)
    check(not bracket_hi.stable(), "fixed dt = 2x Gershgorin, 400 steps: unstable")
    lo, hi = sk.largest_stable_dt(case, lo, hi, 400, 4)
    print("  largest stable dt in [%.4g, %.4g] s = [%.3f, %.3f] x 0.125 h^2 rho/mu; Gershgorin %.3f x"
          % (lo, hi, lo / case.nominal, hi / case.nominal, gershgorin / case.nominal))
    check(gershgorin < hi, "the Gershgorin limit %.4g s lies below the measured limit (%.4g, %.4g] s" % (gershgorin, lo,
                                                                                                        hi))
    # 3. 1.5x the measured limit: detected, diagnosed, earlier output intact.
    dt = 1.5 * hi
    r = case.run(2000, dt, write_every=10)
    log = r.stdout + r.stderr
    check(r.returncode != 0, "fixed dt %.4g s (%.3f x nominal, 1.5x the measured limit): exit %d after %d steps"
          % (dt, dt / case.nominal, r.returncode, r.steps))
    message = r.stderr.strip().splitlines()[-1] if r.stderr.strip() else ""
    print("  diagnosis: " + message[:400])
    check(("blow-up" in message or "collapsed" in message) and "viscous" in message,
          "the diagnosis reports the blow-up and lists the viscous limit")
    # By the blow-up the grown speeds make cfl the binding limit; the diagnosis must still name
    # the limit the fixed dt exceeded from the first step on.
    exceeded = re.search(r"dt (\S+) s exceeded the viscous limit (\S+) s from step 1 of this run on", message)
    check(exceeded is not None and abs(float(exceeded.group(1)) / dt - 1) < 1e-3
          and float(exceeded.group(2)) < float(exceeded.group(1)),
          "the diagnosis names the viscous limit as exceeded from step 1 on (%s)"
          % (exceeded.group(0) if exceeded else "not named"))
    check("exceeds the viscous stability limit" in log, "the log warns that the fixed deltaT exceeds the viscous "
          "stability limit")
    written = [d for d in casekit.time_dirs(case.path) if d != "0"]
    listed = [f.split("/")[0] for _, f in casekit.series(case.path)]
    intact = len(written) > 0 and all(name in listed for name in written)
    for name in written:
        U = casekit.read(case.path, name).point_data["U"]
        intact = intact and bool(np.isfinite(U).all())
    check(intact, "%d time directories written before the blow-up read back finite and the .pvd lists them (%s)"
          % (len(written), " ".join(listed)))
    check(r.energy is not None and r.finite() and r.steps > 0,
          "energy.dat keeps its %d finite rows up to the blow-up" % (r.steps + 1 if r.energy is not None else 0))


def decay_error(case, dt, end_time):
    steps = max(1, math.ceil(end_time / dt - 1e-9))
    r = case.run(steps, end_time / steps)
    return r, (r.rate_error() if r.finite() else float("inf"))


def implicit(spacings):
    errors = []
    for spacing in spacings:
        case = sk.Case(100.0, "implicit", "laplacian", "quintic", spacing)
        r = case.run(50, 100 * case.nominal)
        check(r.stable(), "dx %g: implicit at 100x nominal (%.4g s), 50 steps: stable, rate error %.2f%%"
              % (spacing, 100 * case.nominal, 100 * r.rate_error()))
        b_dt = 8 * math.pi ** 2 * case.mu * 10 * case.nominal
        r, error = decay_error(case, 10 * case.nominal, 4e-4)
        print("  dx %g: implicit at 10x nominal (%.4g s, b dt %.3f), %d steps: decay rate %.2f (exact %.2f), error "
              "%.2f%%" % (spacing, 10 * case.nominal, b_dt, r.steps, r.rate(), case.decay_rate, 100 * error))
        check(r.stable(), "dx %g: 10x stable" % spacing)
        errors.append(error)
    check(errors[-1] <= 0.05, "rate error at 10x %.2f%% <= 5%% at dx %g" % (100 * errors[-1], spacings[-1]))
    if len(errors) > 1:
        check(all(b < a for a, b in zip(errors, errors[1:])), "the error falls with resolution: %s"
              % ", ".join("%.2f%%" % (100 * e) for e in errors))


def low_re(spacings):
    errors = []
    for spacing in spacings:
        case = sk.Case(1.0, "implicit", "laplacian", "quintic", spacing)
        gershgorin = sk.gershgorin_limit(case.run(1, case.nominal))
        end_time = 3 / abs(case.decay_rate)  # the energy falls by e^-3
        r, error = decay_error(case, 10 * gershgorin, end_time)
        print("  dx %g: Re = 1, implicit at 10x the explicit limit (%.4g s = %.2f x nominal), %d steps: decay rate "
              "%.4f (exact %.4f), error %.2f%%, solver wall %.1f s" % (spacing, 10 * gershgorin,
                                                                      10 * gershgorin / case.nominal, r.steps,
                                                                      r.rate(), case.decay_rate, 100 * error,
                                                                      r.solver_wall))
        check(r.stable(), "dx %g: stable" % spacing)
        errors.append(error)
    check(errors[-1] <= 0.02, "Re = 1 rate error at 10x the explicit limit %.2f%% <= 2%% at dx %g"
          % (100 * errors[-1], spacings[-1]))
    if len(errors) > 1:
        check(all(b < a for a, b in zip(errors, errors[1:])), "the error falls with resolution: %s"
              % ", ".join("%.2f%%" % (100 * e) for e in errors))


mode = sys.argv[1]
if mode == "explicit":
    explicit(sys.argv[2], float(sys.argv[3]))
elif mode == "implicit":
    implicit([float(s) for s in sys.argv[2:]])
elif mode == "lowRe":
    low_re([float(s) for s in sys.argv[2:]])
else:
    sys.exit("unknown mode " + mode)
check.finish()
