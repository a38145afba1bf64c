#!/usr/bin/python3
"""Melting and rounding of a grain: the liquid fraction and the grain's departure from a ball against t, with the melting
and rounding times (their definitions: etc/python/spheruleRounding.py). Writes meltingCube.png.

    ./plot.py [CASE] [--threshold E]"""
import os
import sys

sys.path.insert(0, os.path.join(os.environ.get("SPHERULE_ETC") or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc"), "python"))
from spheruleRounding import main, roundness_excess, times  # noqa: E402,F401 (the tests use times)

if __name__ == "__main__":
    main("meltingCube.png")
