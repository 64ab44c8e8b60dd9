#!/usr/bin/env python3
"""Runs scripts/check-layering on a fixture tree and checks its exit status and its output.

Usage: run_checker_test.py [--over BASE] FIXTURE EXPECT_RC EXPECT_REGEX...

With --over, BASE is copied into a temporary folder and FIXTURE is laid over it (so a bad fixture
holds only the files that break the layering); without it the checker runs on FIXTURE in place.
Passes when the checker exits with EXPECT_RC and every EXPECT_REGEX (Python syntax, multi-line
mode) is found in its combined stdout and stderr.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

CHECKER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "check-layering")


def run(root):
    proc = subprocess.run([sys.executable, CHECKER, root], stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    return proc.returncode, proc.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--over", metavar="BASE", help="fixture to copy first and lay FIXTURE over")
    ap.add_argument("fixture")
    ap.add_argument("expect_rc", type=int)
    ap.add_argument("expect_regex", nargs="+")
    args = ap.parse_args()

    if args.over:
        with tempfile.TemporaryDirectory(prefix="check-layering-") as tmp:
            root = os.path.join(tmp, "tree")
            shutil.copytree(args.over, root)
            shutil.copytree(args.fixture, root, dirs_exist_ok=True)
            rc, output = run(root)
    else:
        rc, output = run(args.fixture)
    sys.stdout.write(output)

    failures = []
    if rc != args.expect_rc:
        failures.append(f"exit status {rc}, expected {args.expect_rc}")
    for pattern in args.expect_regex:
        if not re.search(pattern, output, re.MULTILINE):
            failures.append(f"output does not match {pattern!r}")
    for f in failures:
        print(f"run_checker_test: FAIL: {os.path.basename(os.path.normpath(args.fixture))}: {f}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
