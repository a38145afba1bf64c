"""Stefan slab (VALIDATION.md H2): tutorials/phaseChange/stefanSlab as committed, with the
model and the initial solid temperature chosen by the arguments:
  test_stefan.py effectiveCapacity|enthalpy twoPhase|onePhase [none|kernel]
(the third: effectiveCapacity's latentSpreading, default the solver's, none; SPEC.md 4)
twoPhase: T_s0 from the tutorial (St_l = St_s = 0.1, lambda 0.189134); onePhase: T_s0 = Tm - dT
(SPEC.md 4), compared with the two-phase solution for that T_s0 (lambda by bisection).
Thresholds: front error <= 1% (dT = 0.05 (Tw - Tm)), liquid theta relative L2 <= 2%, at least
20 particles across the melt layer at the end."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import casekit  # noqa: E402

FRONT_TOLERANCE = 0.01
PROFILE_TOLERANCE = 0.02
MIN_LAYER_PARTICLES = 20


def main():
    model_name, variant = sys.argv[1], sys.argv[2]
    case = casekit.copy_case("phaseChange/stefanSlab", name="stefan")
    casekit.set_entry(case, "constant/physicsProperties", "phaseChange.model", model_name)
    if len(sys.argv) > 3:
        casekit.set_entry(case, "constant/physicsProperties", "phaseChange.latentSpreading", sys.argv[3])
        model_name += " latentSpreading " + sys.argv[3]
    stefan = casekit.plot_module(case)
    if variant == "onePhase":
        Tm = stefan.entry(case, "constant/thermophysicalProperties", "Tm")
        dT = stefan.entry(case, "constant/thermophysicalProperties", "dT")
        casekit.set_entry(case, "system/particleDict", "regions.slab.T", repr(Tm - dT))
    casekit.run_allrun(case)
    model = stefan.Stefan(case)
    assert model.dT <= 0.05 * (model.Tw - model.Tm) + 1e-12
    t, f = stefan.series(case)[-1]
    s, front_err, profile_err = stefan.measure(case, casekit.read_vtu(f), t, model)
    layer = model.front(t) / model.dx
    ok = front_err <= FRONT_TOLERANCE and profile_err <= PROFILE_TOLERANCE and layer >= MIN_LAYER_PARTICLES
    print("%s %s: lambda %.6f (St_l %.4g, St_s %.4g), t %.4g: front %.5f m vs %.5f m, error %.3f%% (<= %.0f%%); "
          "theta L2 %.3f%% (<= %.0f%%); %.1f particles across the layer  %s"
          % (model_name, variant, model.lam, model.st_l, model.st_s, t, s, model.front(t), 100 * front_err,
             100 * FRONT_TOLERANCE, 100 * profile_err, 100 * PROFILE_TOLERANCE, layer, "ok" if ok else "FAIL"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
