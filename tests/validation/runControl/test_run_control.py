#!/usr/bin/env python3
"""Run control during a run: SIGINT/SIGTERM write the current state and stop; with
runTimeModifiable yes, `stopAt writeNow` and a lowered endTime take effect while running.
Uses a long, cheap run of tutorials/basic/blockAndDisc (many small steps, rare writes)."""
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
import casekit  # noqa: E402


def long_case(name):
    case = casekit.copy_case("basic/blockAndDisc", name)
    casekit.set_entry(case, "system/controlDict", "endTime", "1e9")
    casekit.set_entry(case, "system/controlDict", "maxDeltaT", "1e-3")
    casekit.set_entry(case, "system/controlDict", "writeInterval", "1e8")
    casekit.set_entry(case, "system/controlDict", "logInterval", "100000")
    casekit.run(["spheruleParticles"], cwd=case)
    return case


def start(case):
    log = open(os.path.join(case, "log.spherule"), "w")
    return subprocess.Popen(["spherule"], cwd=case, env=casekit.environment(), stdout=log, stderr=subprocess.STDOUT)


def wait_running(case, proc, seconds=1.5):
    time.sleep(seconds)
    if proc.poll() is not None:
        raise RuntimeError("spherule ended early in %s" % case)


def finished(proc, timeout=60):
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        return None


def check_stopped_with_write(case, status, label):
    problems = []
    if status is None:
        return ["%s: did not stop within 60 s" % label]
    dirs = casekit.time_dirs(case)
    if len(dirs) != 2 or float(dirs[-1]) <= 0:
        problems.append("%s: expected the initial and one written time, found %s" % (label, dirs))
    else:
        listed = [f for _, f in casekit.series(case)]
        if listed != [d + "/particles.vtu" for d in dirs]:
            problems.append("%s: .pvd lists %s" % (label, listed))
        mesh = casekit.read(case, dirs[-1])
        if casekit.field_data(mesh, "timeIndex") < 1:
            problems.append("%s: written state has no steps" % label)
    leftovers = [f for f in os.listdir(case) if "tmp" in f.lower()]
    if leftovers:
        problems.append("%s: temporary files left: %s" % (label, leftovers))
    return problems


def main():
    problems = []
    for sig in (signal.SIGINT, signal.SIGTERM):
        label = signal.Signals(sig).name
        case = long_case(label)
        proc = start(case)
        wait_running(case, proc)
        proc.send_signal(sig)
        status = finished(proc)
        problems += check_stopped_with_write(case, status, label)
        print("%s: exit status %s, times %s" % (label, status, casekit.time_dirs(case)))

    case = long_case("writeNow")
    proc = start(case)
    wait_running(case, proc)
    casekit.set_entry(case, "system/controlDict", "stopAt", "writeNow")
    status = finished(proc)
    problems += check_stopped_with_write(case, status, "stopAt writeNow")
    if status not in (0, None):
        problems.append("stopAt writeNow: exit status %s, expected 0" % status)
    print("stopAt writeNow: exit status %s, times %s" % (status, casekit.time_dirs(case)))

    case = long_case("endTime")
    proc = start(case)
    wait_running(case, proc)
    casekit.set_entry(case, "system/controlDict", "endTime", "0.5")
    status = finished(proc)
    if status != 0:
        problems.append("lowered endTime: exit status %s, expected 0" % status)
    dirs = casekit.time_dirs(case)
    if not dirs or float(dirs[-1]) <= 0:
        problems.append("lowered endTime: no final time written (%s)" % dirs)
    print("lowered endTime: exit status %s, times %s" % (status, dirs))

    for p in problems:
        print("FAIL", p)
    print("%d passed, %d failed" % (4 - min(4, len(problems)), min(4, len(problems))))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
