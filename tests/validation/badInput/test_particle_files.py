#!/usr/bin/env python3
"""Particle files and the case on (re)start: a particles.vtu that is inconsistent or out of
range gives one located error `<time>/particles.vtu: FIELD: message`, exit 1, and nothing
written or changed; stale temporary files of a killed run are removed at restart; the case
lock refuses a second writer and is taken over from a dead one. Every case copies one
prepared tutorials/basic/blockAndDisc (its solver run takes well under a second)."""
import os
import re
import shutil
import signal
import socket
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import casekit  # noqa: E402
from particlefile import ParticleFile  # noqa: E402

LOCK = ".spherule.lock"


def prepared_cases():
    """(fresh, ran): 0/ only, and 0, 0.25 and 0.5 written by the solver (startFrom latestTime)."""
    fresh = casekit.copy_case("basic/blockAndDisc", "fresh")
    casekit.set_entry(fresh, "system/controlDict", "startFrom", "latestTime")
    casekit.run(["spheruleParticles"], cwd=fresh)
    ran = os.path.join(os.path.dirname(fresh), "ran")
    shutil.copytree(fresh, ran)
    casekit.set_entry(ran, "system/controlDict", "endTime", "0.5")
    casekit.run(["spherule"], cwd=ran)
    casekit.set_entry(ran, "system/controlDict", "endTime", "1")
    return fresh, ran


def copy_of(case, name):
    dst = os.path.join(os.path.dirname(case), name)
    shutil.copytree(case, dst)
    return dst


def edit_particles(time_name, change, source=None):
    """An edit of <case>/<time_name>/particles.vtu (read from `source` if given) by change(file)."""
    def edit(case):
        path = os.path.join(case, time_name, "particles.vtu")
        f = ParticleFile(os.path.join(case, source or time_name, "particles.vtu"))
        change(f)
        f.write(path)
    return edit


def set_point(field, index, value):
    def change(f):
        f.point_data[field][index] = value
    return change


def drop_field_data(name):
    def change(f):
        del f.field_data[name]
    return change


def edit_number_of_points(case):
    """NumberOfPoints edited in the solver's own (raw appended) file, everything else kept."""
    path = os.path.join(case, "0", "particles.vtu")
    with open(path, "rb") as fh:
        raw = fh.read()
    count = int(re.search(rb'NumberOfPoints="(\d+)"', raw).group(1))
    with open(path, "wb") as fh:
        fh.write(raw.replace(b'NumberOfPoints="%d"' % count, b'NumberOfPoints="%d"' % (count - 10), 1))


def duplicate_id(f):
    f.point_data["id"][5] = f.point_data["id"][4]


def time_mismatch(f):
    f.field_data.update(time=123.0, timeIndex=5.0, deltaT=0.01, deltaT0=0.01)


def outside_domain(case):
    f = ParticleFile(os.path.join(case, "0", "particles.vtu"))
    lo, hi = f.points.min(axis=0) - 0.1, f.points.max(axis=0) + 0.1
    with open(os.path.join(case, "constant", "domain"), "w") as fh:
        fh.write("min (%r %r -1);\nmax (%r %r 1);\n" % (lo[0], lo[1], hi[0], hi[1]))
    f.points[7, 0] = hi[0] + 0.5
    f.write(os.path.join(case, "0", "particles.vtu"))


def lock_held_by(pid):
    def edit(case):
        with open(os.path.join(case, LOCK), "w") as fh:
            fh.write("pid %d\nhost %s\napplication spherule\n" % (pid, socket.gethostname()))
    return edit


# name, prepared case ("fresh" or "ran"), edit, application, expected file, message regex
ERRORS = [
    ("edited NumberOfPoints", "fresh", edit_number_of_points, "spherule",
     "0/particles.vtu", r"NumberOfPoints: the points hold more values than NumberOfPoints 1306 x 3"),
    ("zero particles", "fresh", edit_particles("0", lambda f: f.keep(0)), "spherule",
     "0/particles.vtu", r"NumberOfPoints: the particle file holds no particles"),
    ("phase 7", "fresh", edit_particles("0", set_point("phase", 3, 7)), "spherule",
     "0/particles.vtu", r"phase: particle 3 \(id \d+\) has phase 7"),
    ("negative mass", "fresh", edit_particles("0", set_point("m", 3, -1e-3)), "spherule",
     "0/particles.vtu", r"m: particle 3 \(id \d+\) has m = -0.001 kg; it must be > 0"),
    ("h 0", "fresh", edit_particles("0", set_point("h", 3, 0.0)), "spherule",
     "0/particles.vtu", r"h: particle 3 \(id \d+\) has h = 0 m; it must be > 0"),
    ("h NaN", "fresh", edit_particles("0", set_point("h", 3, np.nan)), "spherule",
     "0/particles.vtu", r"h: particle 3 \(id \d+\) has the non-finite value nan"),
    ("duplicate ids", "fresh", edit_particles("0", duplicate_id), "spherule",
     "0/particles.vtu", r"id: particles 4 and 5 have the same id"),
    ("missing deltaT", "fresh", edit_particles("0", drop_field_data("deltaT")), "spherule",
     "0/particles.vtu", r"deltaT: field data missing"),
    ("latest time without time", "ran", edit_particles("0.5", drop_field_data("time")), "spherule",
     "0.5/particles.vtu", r"time: field data missing"),
    ("time 123 in 0.0525", "fresh", edit_particles("0.0525", time_mismatch, source="0"), "spherule",
     "0.0525/particles.vtu", r"time: the file's time 123 is not the time of its directory 0.0525"),
    ("particle outside the domain", "fresh", outside_domain, "spherule",
     "0/particles.vtu", r"Points: particle 7 \(id \d+\) at \(.*\) lies outside the domain box"),
    ("lock held (solver)", "ran", lock_held_by(os.getpid()), "spherule",
     LOCK, r"the case is in use by spherule \(pid %d on " % os.getpid()),
    ("lock held (particles)", "ran", lock_held_by(os.getpid()), "spheruleParticles",
     LOCK, r"the case is in use by spherule \(pid %d on " % os.getpid()),
]


def located_error(case, app, expected_file, pattern):
    """The bad-input contract: exit 1, one error line naming the file and matching the
    pattern, no file written, changed or removed. Returns the problems ('' if none)."""
    before = casekit.snapshot(case)
    result = casekit.run([app], cwd=case, check=False, timeout=120)
    lines = [l for l in result.stderr.splitlines() if l.strip() and not l.startswith(app + " (Spherule")]
    problems = []
    if result.returncode != 1:
        problems.append("exit status %d, expected 1" % result.returncode)
    if len(lines) != 1:
        problems.append("expected one error line, got %r" % lines)
    elif not lines[0].startswith(expected_file + ": ") or not re.search(pattern, lines[0]):
        problems.append("error %r does not name %s and match /%s/" % (lines[0], expected_file, pattern))
    changed = casekit.changed_files(before, casekit.snapshot(case))
    if changed:
        problems.append("wrote or changed %s" % changed)
    return "; ".join(problems), (lines[0] if lines else "")


def dead_pid():
    """The pid of a process that has ended (and been reaped)."""
    child = subprocess.Popen(["true"])
    child.wait()
    return child.pid


def check_restart_cleans_up(ran):
    """A stale lock (dead pid) and stale temporary files: the restart takes the lock over,
    removes the files, each with a log line, runs to the end and releases the lock."""
    case = copy_of(ran, "staleLockAndTemporaries")
    lock_held_by(dead_pid())(case)
    stale = [os.path.join("0.25", ".particles.vtu.tmp.4194301.17"), ".staleLockAndTemporaries.pvd.tmp.4194301.3"]
    for f in stale:
        open(os.path.join(case, f), "wb").close()
    result = casekit.run(["spherule"], cwd=case, check=False, timeout=120)
    return [
        ("stale lock taken over", result.returncode == 0 and "Took over the stale case lock" in result.stdout,
         next((l for l in result.stdout.splitlines() if "stale case lock" in l), "exit %d" % result.returncode)),
        ("stale temporaries removed", not any(os.path.exists(os.path.join(case, f)) for f in stale) and
         "Removed 2 stale temporary files" in result.stdout,
         next((l for l in result.stdout.splitlines() if "stale temporary" in l), "no log line")),
        ("lock released at the end", not os.path.exists(os.path.join(case, LOCK)), ""),
    ]


def check_lock_released_on_stop(fresh):
    """SIGTERM: the run writes its state, ends with exit 0 and removes its lock."""
    case = copy_of(fresh, "stopped")
    casekit.set_entry(case, "system/controlDict", "endTime", "1e9")
    casekit.set_entry(case, "system/controlDict", "writeInterval", "1e9")  # at most 1e7 output times
    process = subprocess.Popen(["spherule"], cwd=case, env=casekit.environment(), stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    for line in process.stdout:  # the loop has started (and the lock is held) once this is printed
        if line.startswith("Starting time loop"):
            break
    held = os.path.exists(os.path.join(case, LOCK))
    process.send_signal(signal.SIGTERM)
    process.communicate(timeout=120)
    ok = held and process.returncode == 0 and not os.path.exists(os.path.join(case, LOCK))
    return [("lock released on SIGTERM", ok, "held while running: %s, exit %d" % (held, process.returncode))]


def main():
    fresh, ran = prepared_cases()
    failures = 0
    for name, base, edit, app, expected_file, pattern in ERRORS:
        case = copy_of(fresh if base == "fresh" else ran, re.sub(r"\W+", "_", name))
        edit(case)
        problem, line = located_error(case, app, expected_file, pattern)
        print("%s %-28s %s" % ("ok  " if not problem else "FAIL", name, problem or line))
        failures += bool(problem)
    for name, ok, detail in check_restart_cleans_up(ran) + check_lock_released_on_stop(fresh):
        print("%s %-28s %s" % ("ok  " if ok else "FAIL", name, detail))
        failures += not ok
    print("%d failed" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
