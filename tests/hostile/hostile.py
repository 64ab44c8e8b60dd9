#!/usr/bin/env python3
"""The hostile-input corpus: PolyVox's command line against inputs made to break it.

Each `cases_*.py` beside this file defines `cases()`, a list of `Case`s: the arguments, a setup
that makes the inputs in the case's own folder, and what must hold afterwards. For every case the
runner checks what a user would see:

  * the exit status (non-zero unless the case says otherwise), within `time_s` seconds;
  * a message matching `message` (a regular expression over stderr and stdout; cases name the
    file and the place, e.g. "bad.ply: face 3 uses vertex 9"), and never a bare exception text
    (`std::bad_alloc`, `[json.exception...`, `basic_filebuf::...`);
  * a memory bound: the address space is limited to `mem_mb` MiB (RLIMIT_AS, like `ulimit -v`);
    under AddressSanitizer (--asan), which reserves terabytes of address space, ASan's own
    hard_rss_limit_mb does the same;
  * a full disk, where a case asks for one: `fsize_kb` limits the size of any file the process
    writes (RLIMIT_FSIZE, like `ulimit -f`; no mount, no root), so a write past it fails;
  * that nothing else was written or lost: every file in the case's folder (HOME is inside it, so
    ~/PolyVox is too) is compared before and after; only `writes` may appear or change, and
    whatever `keeps` names must be byte-for-byte as the setup left it.

Usage: hostile.py POLYVOX [--asan] [-k SUBSTRING] [-j JOBS] [--keep]
"""
import argparse
import hashlib
import importlib.util
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, List, Optional

HERE = Path(__file__).resolve().parent
SOURCE = HERE.parent.parent

# What an error must never be: a library's text with no file and no place.
RAW_ERRORS = re.compile(
    r"std::bad_alloc|\[json\.exception|basic_filebuf::|terminate called|Segmentation fault|"
    r"AddressSanitizer|runtime error:|stoi|stod|vector::_M|basic_string::_M")


@dataclass
class Case:
    name: str
    args: List[str]                      # "{d}" is the case's folder, "{src}" the source tree
    setup: Optional[Callable[[Path], None]] = None
    exit: Optional[int] = None           # None: any non-zero status
    message: Optional[str] = None        # regex that stdout + stderr must match
    time_s: float = 20.0
    mem_mb: int = 3072
    writes: List[str] = field(default_factory=list)  # paths (relative to the folder) that may change
    keeps: List[str] = field(default_factory=list)   # paths that must be unchanged (and still there)
    check: Optional[Callable[[Path, "Result"], Optional[str]]] = None  # returns an error or None
    env: dict = field(default_factory=dict)
    stdin: Optional[bytes] = None
    fsize_kb: Optional[int] = None       # RLIMIT_FSIZE (`ulimit -f`): a full disk without a mount


@dataclass
class Result:
    code: int
    out: str
    seconds: float


GLTF_VALIDATE = SOURCE / "tests" / "tools" / "gltf_validate.mjs"


def gltf_valid(path: Path) -> Optional[str]:
    """None when the Khronos glTF validator (tests/tools/gltf_validate.mjs) finds no error and no
    warning in the .glb or .gltf at `path`; else what it said. A missing node or validator package
    is a failure too (scripts/setup installs both)."""
    try:
        proc = subprocess.run(["node", str(GLTF_VALIDATE), str(path)], capture_output=True, text=True,
                              timeout=120)
    except FileNotFoundError:
        return "node is missing, so the glTF validator cannot run: run scripts/setup"
    except subprocess.TimeoutExpired:
        return f"the glTF validator ran for more than 120 s on {path.name}"
    if proc.returncode == 0:
        return None
    return f"the glTF validator exited with {proc.returncode} on {path.name}:\n" + (proc.stdout + proc.stderr)[-3000:]


def tree(folder: Path):
    """Every regular file under `folder` (relative path -> sha256), links and special files by kind."""
    found = {}
    for root, dirs, files in os.walk(folder, followlinks=False):
        for name in files + [d for d in dirs if os.path.islink(os.path.join(root, d))]:
            p = Path(root) / name
            rel = str(p.relative_to(folder))
            if p.is_symlink():
                found[rel] = "link:" + os.readlink(p)
            elif p.is_file():
                h = hashlib.sha256()
                with open(p, "rb") as f:
                    for block in iter(lambda: f.read(1 << 20), b""):
                        h.update(block)
                found[rel] = h.hexdigest() + ":%o" % (p.stat().st_mode & 0o7777)
            else:
                found[rel] = "special"
    return found


def limited(command, mem_mb, fsize_kb=None):
    """`command` under prlimit(1): the address space (None: no limit, for ASan), no core files, and
    the largest file it may write. prlimit rather than a preexec_fn, which is unsafe with the
    runner's threads."""
    limits = ["--core=0"]
    if mem_mb is not None:
        limits.append(f"--as={mem_mb << 20}")
    if fsize_kb is not None:
        limits.append(f"--fsize={fsize_kb << 10}")
    return ["prlimit"] + limits + ["--"] + command


def run_case(polyvox: str, case: Case, folder: Path, asan: bool):
    """Runs one case; returns (the problems or None, seconds)."""
    start = time.monotonic()
    error = check_case(polyvox, case, folder, asan)
    return error, time.monotonic() - start


def check_case(polyvox: str, case: Case, folder: Path, asan: bool) -> Optional[str]:
    (folder / "home").mkdir(parents=True)
    if case.setup:
        case.setup(folder)
    before = tree(folder)
    args = [a.replace("{d}", str(folder)).replace("{src}", str(SOURCE)) for a in case.args]
    env = dict(os.environ)
    env["HOME"] = str(folder / "home")
    env.pop("DISPLAY", None)
    env.pop("WAYLAND_DISPLAY", None)
    env["XR_RUNTIME_JSON"] = str(folder / "no-such-runtime.json")
    env.update(case.env)
    if asan:
        env["ASAN_OPTIONS"] = (f"hard_rss_limit_mb={case.mem_mb}:allocator_may_return_null=1:"
                               "detect_leaks=0:abort_on_error=0:exitcode=99")
        env["UBSAN_OPTIONS"] = "print_stacktrace=1:halt_on_error=1:exitcode=98"
    start = time.monotonic()
    proc = subprocess.Popen(limited([polyvox] + args, None if asan else case.mem_mb, case.fsize_kb),
                            cwd=folder, env=env, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, start_new_session=True)
    budget = case.time_s * (4 if asan else 1)
    try:
        out, _ = proc.communicate(case.stdin, timeout=budget)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate()
        return f"still running after {budget:.0f} s (killed); its output:\n{out.decode(errors='replace')[-2000:]}"
    seconds = time.monotonic() - start
    text = out.decode(errors="replace")
    result = Result(proc.returncode, text, seconds)
    problems = []
    if proc.returncode < 0:
        problems.append(f"killed by signal {-proc.returncode}")
    elif case.exit is None and proc.returncode == 0:
        problems.append("exit status 0 (a failure must exit non-zero)")
    elif case.exit is not None and proc.returncode != case.exit:
        problems.append(f"exit status {proc.returncode}, not {case.exit}")
    if case.message and not re.search(case.message, text, re.M):
        problems.append(f"no message matching /{case.message}/")
    if RAW_ERRORS.search(text):
        problems.append(f"a raw library error: {RAW_ERRORS.search(text).group(0)!r}")
    after = tree(folder)
    allowed = [re.compile(w.replace("{d}/", "")) for w in case.writes]
    for rel in sorted(set(before) | set(after)):
        if before.get(rel) == after.get(rel):
            continue
        if any(a.fullmatch(rel) for a in allowed) and rel not in case.keeps:
            continue
        what = "appeared" if rel not in before else "vanished" if rel not in after else "changed"
        problems.append(f"{rel} {what}")
    if case.check and not problems:
        error = case.check(folder, result)
        if error:
            problems.append(error)
    if problems:
        return "; ".join(problems) + f"\n  ({seconds:.2f} s) output:\n" + \
            "\n".join("    " + line for line in text.splitlines()[-15:])
    return None


def load_cases():
    cases = []
    for path in sorted(HERE.glob("cases_*.py")):
        spec = importlib.util.spec_from_file_location(path.stem, path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        for c in module.cases():
            c.name = f"{path.stem[len('cases_'):]}/{c.name}"
            cases.append(c)
    return cases


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("polyvox")
    parser.add_argument("--asan", action="store_true", help="the binary is built with ASan + UBSan")
    parser.add_argument("-k", default="", help="run only the cases whose name contains this")
    parser.add_argument("--keep", action="store_true", help="keep the case folders")
    parser.add_argument("-j", type=int, default=1, help="cases run at once")
    a = parser.parse_args()
    if not os.access(a.polyvox, os.X_OK):
        print(f"hostile: {a.polyvox} is not an executable", file=sys.stderr)
        return 2
    if a.asan:
        os.environ["POLYVOX_HOSTILE_ASAN"] = "1"  # a case may size itself for the slower binary
    cases = [c for c in load_cases() if a.k in c.name]
    if not cases:
        print("hostile: no case matches", file=sys.stderr)
        return 2
    root = Path(tempfile.mkdtemp(prefix="polyvox_hostile_"))
    failed = []
    polyvox = os.path.abspath(a.polyvox)  # cases run in their own folders

    def one(i):
        return run_case(polyvox, cases[i], root / f"{i:03d}", a.asan)

    with ThreadPoolExecutor(max_workers=max(1, a.j)) as pool:
        for case, (error, seconds) in zip(cases, pool.map(one, range(len(cases)))):
            print(f"{'FAIL' if error else 'ok  '} {seconds:6.2f} s  {case.name}" + (f": {error}" if error else ""),
                  flush=True)
            if error:
                failed.append(case.name)
    if not a.keep:
        shutil.rmtree(root, ignore_errors=True)
    else:
        print(f"hostile: the case folders are in {root}")
    print(f"hostile: {len(cases) - len(failed)} of {len(cases)} cases passed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
