#!/usr/bin/env python3
"""Conformance check of spheruleDict against OpenFOAM's foamDictionary (the oracle CASES.md
names), run where OpenFOAM is installed (Debian package `openfoam`; not a dependency of
Spherule). For every entry of every dictionary file of the tutorials, and of a file that
uses macros, includes, counted lists, dimensioned values and strings, it compares
`spheruleDict FILE -entry a.b` with `foamDictionary FILE -entry a/b -value`, ignoring
white space differences. Prints a table and a count; exits 0 (a benchmark never fails).

usage: compare.py [BUILD_DIR]"""
import os
import shutil
import subprocess
import sys
import tempfile

PROJECT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = sys.argv[1] if len(sys.argv) > 1 else os.path.join(PROJECT, "build")
SPHERULE_DICT = os.path.join(BUILD, "bin", "spheruleDict")

SAMPLE = r"""FoamFile { version 2.0; format ascii; class dictionary; object sample; }
#include "included"
dx          0.01;
spacing     $dx;
rho         [1 -3 0 0 0 0 0] 1100;
named       rho [1 -3 0 0 0 0 0] 998.2;
g           (0 0 -9.81);
list        (1 2 3);
counted     3(4 5 6);
words       (x y);
name        "quoted string";
flag        on;
outer
{
    inner   $dx;
    sub     { deep 42; }
    fromParent $..spacing;
}
copy        $outer.sub.deep;
merged
{
    $outer;
    extra 1;
}
later       5;
later       6;
"""
INCLUDED = "fromInclude 7;\n"


FOAM_ENV = dict(os.environ)
FOAM_ENV.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")  # Debian's layout: its etc/controlDict


def run(cmd, cwd):
    env = dict(FOAM_ENV, PWD=os.path.realpath(cwd))
    r = subprocess.run(cmd, cwd=os.path.realpath(cwd), capture_output=True, text=True, env=env)
    return r.returncode, r.stdout.strip(), r.stderr.strip()


def leaf_entries(path, cwd, prefix=""):
    cmd = [SPHERULE_DICT, path, "-keywords"] + (["-entry", prefix] if prefix else [])
    status, out, _ = run(cmd, cwd)
    if status != 0:
        return []
    entries = []
    for key in out.split():
        full = prefix + "." + key if prefix else key
        status2, sub, _ = run([SPHERULE_DICT, path, "-keywords", "-entry", full], cwd)
        if status2 == 0 and sub and run([SPHERULE_DICT, path, "-entry", full], cwd)[1].count(";"):
            entries += leaf_entries(path, cwd, full)
        else:
            entries.append(full)
    return entries


def normalise(text):
    """Tokens with numbers compared by value at 6 significant digits: foamDictionary re-prints
    numbers at its default writePrecision 6 (1e-8 as 1e-08, 0.1050625 as 0.105063), where
    spheruleDict prints them as written."""
    tokens = []
    for c in "()[]":
        text = text.replace(c, " %s " % c)
    for t in text.split():
        try:
            tokens.append("%.6g" % float(t))
        except ValueError:
            tokens.append(t)
    return " ".join(tokens)


def main():
    if not shutil.which("foamDictionary"):
        print("foamDictionary not found: install Debian's openfoam package to run this check")
        return 0
    # foamDictionary runs in a case (it reads system/controlDict): run both from the case root.
    work = tempfile.mkdtemp(prefix="dictOracle_")
    os.makedirs(os.path.join(work, "system"))
    with open(os.path.join(work, "system", "sample"), "w") as fh:
        fh.write(SAMPLE)
    with open(os.path.join(work, "system", "included"), "w") as fh:
        fh.write(INCLUDED)
    shutil.copy(os.path.join(PROJECT, "tutorials", "basic", "blockAndDisc", "system", "controlDict"),
                os.path.join(work, "system", "controlDict"))
    files = [(work, "system/sample")]
    for root, _, names in os.walk(os.path.join(PROJECT, "tutorials")):
        if os.path.basename(root) in ("system", "constant"):
            for n in names:
                if not n.endswith((".py", ".png")):
                    files.append((os.path.dirname(root), os.path.basename(root) + "/" + n))
    same = differ = 0
    for cwd, name in sorted(files):
        for entry in leaf_entries(name, cwd):
            _, ours, _ = run([SPHERULE_DICT, name, "-entry", entry], cwd)
            status, theirs, err = run(["foamDictionary", name, "-entry", entry.replace(".", "/"), "-value"], cwd)
            if status != 0:
                theirs = "(foamDictionary error: %s)" % err.splitlines()[-1] if err else "(error)"
            if normalise(ours) == normalise(theirs):
                same += 1
            else:
                differ += 1
                rel = os.path.relpath(os.path.join(cwd, name), PROJECT) if cwd != work else name
                print("DIFFER %-60s %-28s spheruleDict: %-30s foamDictionary: %s" % (rel, entry, ours, theirs))
    print("%d entries agree, %d differ" % (same, differ))
    return 0


if __name__ == "__main__":
    sys.exit(main())
