#!/usr/bin/python3
"""Bitwise comparison of tutorial outputs between two builds (a refactoring's check).

    bench/regression/compareTutorials.py REFERENCE_BIN CANDIDATE_BIN [CASE ...] [--work DIR]

Copies each tutorial (default: flow/spinningGrain and rounding/meltingGrain) twice, runs its
Allrun with each build's bin/ first on PATH, and compares every file the runs wrote (time
directories, postProcessing/, the .pvd series) byte for byte; the logs are left out (they hold
wall times). Exit 0 when every file is identical, 1 otherwise (the differing files listed).
A reference build is made from any commit with
    git worktree add /tmp/ref REV && cmake -S /tmp/ref -B /tmp/ref/build && cmake --build /tmp/ref/build
"""
import argparse
import filecmp
import os
import shutil
import subprocess
import sys

top = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run(case_src, dst, bindir):
    if os.path.exists(dst):
        shutil.rmtree(dst)
    shutil.copytree(case_src, dst, ignore=shutil.ignore_patterns("log.*", "[0-9]*", "postProcessing", "*.pvd", "*.png"))
    env = dict(os.environ, PATH=os.path.abspath(bindir) + os.pathsep + os.environ["PATH"],
               SPHERULE_ETC=os.path.join(top, "etc"))
    result = subprocess.run(["./Allrun"], cwd=dst, env=env, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit("%s failed in %s:\n%s%s" % (case_src, dst, result.stdout, result.stderr))


def outputs(case):
    files = []
    for root, _, names in os.walk(case):
        for n in names:
            rel = os.path.relpath(os.path.join(root, n), case)
            if n.startswith("log.") or n.endswith(".png"):
                continue
            if rel.startswith(("constant", "system")) or "/" not in rel and not n.endswith(".pvd"):
                continue
            files.append(rel)
    return sorted(files)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("reference")
    ap.add_argument("candidate")
    ap.add_argument("cases", nargs="*", default=["flow/spinningGrain", "rounding/meltingGrain"])
    ap.add_argument("--work", default="/tmp/spheruleCompare")
    a = ap.parse_args()
    different = []
    for case in a.cases:
        src = os.path.join(top, "tutorials", case)
        ref = os.path.join(a.work, "reference", case)
        new = os.path.join(a.work, "candidate", case)
        run(src, ref, a.reference)
        run(src, new, a.candidate)
        ref_files, new_files = outputs(ref), outputs(new)
        if ref_files != new_files:
            different.append("%s: file lists differ: %s" % (case, sorted(set(ref_files) ^ set(new_files))))
        same = [f for f in ref_files if f in new_files and filecmp.cmp(os.path.join(ref, f), os.path.join(new, f), shallow=False)]
        for f in ref_files:
            if f in new_files and f not in same:
                different.append("%s: %s differs" % (case, f))
        print("%-28s %d files, %d identical" % (case, len(ref_files), len(same)))
    for d in different:
        print(d)
    print("identical" if not different else "DIFFERENT")
    return 0 if not different else 1


if __name__ == "__main__":
    sys.exit(main())
