"""Bad phase-change input (CASES.md, SPEC.md 4), on tutorials/phaseChange/meltingSquare at a
coarse spacing. Errors: one located line `FILE:LINE[:COL]: ENTRY: message` (Tm missing: the
file, as the entry has no line), exit status 1, nothing written by the failing application:
dT = 0 and dT < 0, L < 0, Tm missing with phase change on, phase change on with heat transfer
off, an unknown model name (the valid one suggested). Warning, not error: Tm outside the range
of the initial temperatures and T0 gives a located `Warning:` line, exit 0, and the run
proceeds to its end time."""
import os
import re
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import casekit  # noqa: E402

PROPS = "constant/thermophysicalProperties"
PHYSICS = "constant/physicsProperties"


def remove_entry(key):
    return lambda text: re.sub(r"\n" + key + r"\s[^\n]*", "\n", text)


def main():
    case = casekit.copy_case("phaseChange/meltingSquare", name="badInput")
    # 20 x 20 particles and a few steps: the runs here check input handling, not melting.
    casekit.set_entry(case, "system/particleDict", "spacing", "0.05")
    casekit.set_entry(case, "system/controlDict", "endTime", "0.002")
    casekit.set_entry(case, "system/controlDict", "writeInterval", "0.002")
    pristine = {f: open(os.path.join(case, f)).read() for f in (PROPS, PHYSICS)}
    errors = [
        ("dT zero", PROPS, ("dT", "[0 0 0 1 0 0 0] 0"), None,
         r"^constant/thermophysicalProperties:\d+(:\d+)?: dT: must be positive"),
        ("dT negative", PROPS, ("dT", "-0.5"), None,
         r"^constant/thermophysicalProperties:\d+(:\d+)?: dT: must be positive"),
        ("L negative", PROPS, ("L", "[0 2 -2 0 0 0 0] -20"), None,
         r"^constant/thermophysicalProperties:\d+(:\d+)?: L: must not be negative"),
        ("Tm missing", PROPS, None, remove_entry("Tm"),
         r"^constant/thermophysicalProperties(:\d+)*: Tm: missing required entry"),
        ("heat transfer off", PHYSICS, None,
         lambda text: re.sub(r"\nheatTransfer\s[^\n]*", "\nheatTransfer    off;", text),
         r"^constant/physicsProperties:\d+(:\d+)?: phaseChange: .*heatTransfer on"),
        ("unknown model", PHYSICS, ("phaseChange.model", "enthalphy"), None,
         r"^constant/physicsProperties:\d+(:\d+)?: phaseChange\.model: .*\(did you mean enthalpy\?\)"),
        ("latentSpreading with enthalpy", PHYSICS, ("phaseChange.latentSpreading", "kernel"), None,
         r"^constant/physicsProperties:\d+(:\d+)?: phaseChange\.latentSpreading: applies to model effectiveCapacity only"),
        ("unknown latentSpreading", PHYSICS, None,
         lambda text: re.sub(r"\nphaseChange\s[^\n]*", "\nphaseChange { model effectiveCapacity; latentSpreading kernal; }", text),
         r"^constant/physicsProperties:\d+(:\d+)?: phaseChange\.latentSpreading: .*\(did you mean kernel\?\)"),
    ]
    ok = True

    def prepare(file, setting, edit):
        for f, text in pristine.items():
            with open(os.path.join(case, f), "w") as fh:
                fh.write(text)
        for d in casekit.time_dirs(case) + ["postProcessing"]:
            shutil.rmtree(os.path.join(case, d), ignore_errors=True)
        if setting:
            casekit.set_entry(case, file, *setting)
        if edit:
            path = os.path.join(case, file)
            text = open(path).read()
            with open(path, "w") as fh:
                fh.write(edit(text))

    for label, file, setting, edit, pattern in errors:
        prepare(file, setting, edit)
        ok &= casekit.expect_located_error(case, label, pattern)

    # Tm = 1100 K lies above T0 = 1010 K and T_s0 = 998 K: nothing can melt, which is legal.
    prepare(PROPS, ("Tm", "[0 0 0 1 0 0 0] 1100"), None)
    app, result, _ = casekit.run_until_failure(case)
    warnings = [l for l in (result.stdout + result.stderr).splitlines() if "Warning" in l and "Tm" in l]
    located = [l for l in warnings if re.search(r"constant/thermophysicalProperties(:\d+)*: Tm: .*outside", l)]
    dirs = casekit.time_dirs(case)
    end = dirs[-1] if dirs else "none"
    passed = result.returncode == 0 and bool(located) and end != "none" and abs(float(end) - 0.002) < 1e-9
    ok &= passed
    print("%-18s %-17s exit %d  %s; last time written %s  %s" % ("Tm out of range", app, result.returncode,
                                                                 located[0] if located else "(no warning)", end,
                                                                 "ok" if passed else "FAIL"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
