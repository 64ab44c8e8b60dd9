"""Outputs and the recovery file: every file PolyVox writes is written whole or not at all.

A full disk is a file size limit (`fsize_kb`, RLIMIT_FSIZE): the limit is below the output's size
and above everything else the run writes, so the write fails where a full disk would, without a
mount. Each case starts with an old output in place and checks that it is still there, byte for
byte (`keeps`), after the run says which file it could not write and exits non-zero.
"""
import json
import os
import shutil
import stat
import time
from pathlib import Path

from hostile import SOURCE, Case, gltf_valid

SAMPLE = SOURCE / "assets" / "scenes" / "v1-sample.pvox"
SPHERE = SOURCE / "assets" / "strokes" / "sphere.json"
OLD = b"the old file, which must survive\n" * 4

# A timeline whose right controller paints for a second, in front of the default canvas.
PAINTING_TIMELINE = {
    "interpolation": "linear",
    "keys": [
        {"t": 0.0, "head": {"p": [0.0, 1.6, 0.0], "q": [0, 0, 0, 1]},
         "right": {"grip": {"p": [-0.1, 1.0, -0.6], "q": [0, 0, 0, 1]}, "trigger": 1.0}},
        {"t": 1.0, "right": {"grip": {"p": [0.1, 1.1, -0.6], "q": [0, 0, 0, 1]}, "trigger": 1.0}},
        {"t": 1.2, "right": {"trigger": 0.0}},
    ],
}
REPLAY = ["replay", "{d}/paint.json", "--fps", "10", "--size", "64x48"]


def files(*made):
    """A setup that makes the painting timeline, a copy of the sample scene, and `made` (name ->
    bytes, or a callable taking the folder)."""
    def setup(d: Path):
        (d / "paint.json").write_text(json.dumps(PAINTING_TIMELINE))
        shutil.copy(SAMPLE, d / "scene.pvox")
        for m in made:
            m(d)
    return setup


def old(name, mode=None):
    def make(d: Path):
        p = d / name
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(OLD)
        if mode is not None:
            os.chmod(p, mode)
    return make


def folder(name):
    return lambda d: (d / name).mkdir(parents=True)


def fifo(name):
    return lambda d: os.mkfifo(d / name)


def link(name, target):
    return lambda d: os.symlink(target, d / name)


def temporary(name, age_s):
    """A leftover of an interrupted write beside `name`, `age_s` seconds old."""
    def make(d: Path):
        p = d / name
        p.write_bytes(b"t" * 50000)
        then = time.time() - age_s
        os.utime(p, (then, then))
    return make


def cube_obj(name):
    """A closed cube, 1 m a side."""
    def make(d: Path):
        v = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
        quads = [(1, 3, 4, 2), (5, 6, 8, 7), (1, 2, 6, 5), (3, 7, 8, 4), (1, 5, 7, 3), (2, 4, 8, 6)]
        lines = [f"v {x} {y} {z}" for x, y, z in v] + [f"f {a} {b} {c} {e}" for a, b, c, e in quads]
        (d / name).write_text("\n".join(lines) + "\n")
    return make


def magic(path: Path, expected: bytes):
    """None when the file starts with `expected`, and for a GLB when the glTF validator passes it."""
    data = path.read_bytes()
    if not data.startswith(expected):
        return f"{path.name} does not start with {expected!r}: {data[:16]!r}"
    return gltf_valid(path) if expected == GLB else None


def all_of(*checks):
    def check(d, r):
        for c in checks:
            e = c(d, r)
            if e:
                return e
        return None
    return check


def is_link(name, target, expected_magic):
    def check(d: Path, r):
        p = d / name
        if not p.is_symlink():
            return f"{name} is no longer a symbolic link"
        if os.readlink(p) != target:
            return f"{name} now points at {os.readlink(p)}, not {target}"
        return magic(p, expected_magic)
    return check


def has_mode(name, mode, expected_magic):
    def check(d: Path, r):
        got = stat.S_IMODE((d / name).stat().st_mode)
        if got != mode:
            return f"{name} has mode {got:o}, not {mode:o}"
        return magic(d / name, expected_magic)
    return check


def absent(*names):
    def check(d: Path, r):
        for n in names:
            if (d / n).exists():
                return f"{n} exists"
        return None
    return check


PNG, GLB, PVOX, PLY = b"\x89PNG", b"glTF", b"PVOX", b"ply"
CSV = b"layer,i,j,k"

# Address space: replay needs PoCL and llvmpipe (a normal run peaks near 2 GiB of it).
REPLAY_MB = 4096


def cases():
    c = []

    # ---- 1. A replay never touches the user's recovery file unless asked (--documents) -------
    c.append(Case("timeline-replay-leaves-the-waiting-recovery-file",
                  REPLAY + ["--voxels", "{d}/v.csv"],
                  setup=files(old("home/PolyVox/recovery.pvox")), exit=0,
                  message=r"replayed \d+ frames of .*paint\.json \([1-9][0-9]* segments painted\)",
                  mem_mb=REPLAY_MB, writes=["v.csv"], keeps=["home/PolyVox/recovery.pvox"]))
    c.append(Case("timeline-replay-writes-no-recovery-file",
                  REPLAY, setup=files(), exit=0, message=r"segments painted",
                  mem_mb=REPLAY_MB, check=absent("home/PolyVox")))
    c.append(Case("timeline-replay-with-documents-autosaves-there",
                  REPLAY + ["--documents", "{d}/docs", "--autosave", "0.5"],
                  setup=files(), exit=0, message=r"autosave after \d+ frames: wrote .*docs/recovery\.pvox",
                  mem_mb=REPLAY_MB, writes=["docs/recovery.pvox"],
                  check=lambda d, r: magic(d / "docs" / "recovery.pvox", PVOX)))

    # ---- 4. Links are followed (the link stays) and modes kept (before the full-disk cases: a
    #         replay without a limit fills the kernel cache first) ----------------------------
    c.append(Case("export-through-a-symlink", ["export", "{d}/scene.pvox", "--out", "{d}/model.glb"],
                  setup=files(old("real/model.glb"), link("model.glb", "real/model.glb")), exit=0,
                  writes=["real/model.glb"], check=is_link("model.glb", "real/model.glb", GLB)))
    c.append(Case("export-through-a-dangling-symlink", ["export", "{d}/scene.pvox", "--out", "{d}/model.ply"],
                  setup=files(folder("real"), link("model.ply", "real/new.ply")), exit=0,
                  writes=["real/new.ply"], check=is_link("model.ply", "real/new.ply", PLY)))
    c.append(Case("export-keeps-the-mode", ["export", "{d}/scene.pvox", "--out", "{d}/model.glb"],
                  setup=files(old("model.glb", 0o640)), exit=0, writes=["model.glb"],
                  check=has_mode("model.glb", 0o640, GLB)))
    c.append(Case("script-replay-through-symlinks",
                  ["replay", str(SPHERE), "--png", "{d}/p.png", "--voxels", "{d}/v.csv", "--out", "{d}/s.pvox"],
                  setup=files(old("real/p.png"), old("real/v.csv"), old("real/s.pvox"),
                              link("p.png", "real/p.png"), link("v.csv", "real/v.csv"), link("s.pvox", "real/s.pvox")),
                  exit=0, mem_mb=REPLAY_MB, writes=["real/p.png", "real/v.csv", "real/s.pvox"],
                  check=all_of(is_link("p.png", "real/p.png", PNG), is_link("v.csv", "real/v.csv", CSV),
                               is_link("s.pvox", "real/s.pvox", PVOX))))
    c.append(Case("script-replay-out-through-a-dangling-symlink",
                  ["replay", str(SPHERE), "--out", "{d}/s.pvox"],
                  setup=files(folder("real"), link("s.pvox", "real/new.pvox")), exit=0, mem_mb=REPLAY_MB,
                  writes=["real/new.pvox"], check=is_link("s.pvox", "real/new.pvox", PVOX)))
    c.append(Case("timeline-replay-keeps-modes",
                  REPLAY + ["--png", "{d}/p.png", "--voxels", "{d}/v.csv", "--out", "{d}/s.pvox"],
                  setup=files(old("p.png", 0o600), old("v.csv", 0o604), old("s.pvox", 0o640)),
                  exit=0, mem_mb=REPLAY_MB, writes=["p.png", "v.csv", "s.pvox"],
                  check=all_of(has_mode("p.png", 0o600, PNG), has_mode("v.csv", 0o604, CSV),
                               has_mode("s.pvox", 0o640, PVOX))))

    # ---- 2. Full disk: the old output stays whole, the run says which file, exit non-zero ----
    for ext, size_kb in (("obj", 16), ("ply", 16), ("glb", 16)):
        c.append(Case(f"export-{ext}-full-disk-keeps-the-old-file",
                      ["export", "{d}/scene.pvox", "--out", f"{{d}}/model.{ext}"],
                      setup=files(old(f"model.{ext}")), fsize_kb=size_kb,
                      message=rf"export: .*model\.{ext}: writing failed: File too large",
                      keeps=[f"model.{ext}"], time_s=30,
                      check=lambda d, r: "it said it wrote the file" if "export: wrote" in r.out else None))
    # PoCL writes each kernel's preprocessed source (about 1 MB) to its cache folder on every
    # run, so a replay's limit is above that: the sphere's CSV (10 MB) and a 2560x1440 PNG
    # (1.5 MB) are larger and fail, its scene file (0.3 MB) is smaller and is still written:
    # one output that fails loses none of the others.
    both_fail = (r"(?s)(?=.*--png: [^\n]*p\.png: writing failed: File too large)"
                 r"(?=.*--voxels: [^\n]*v\.csv: writing failed: File too large)"
                 r"(?=.*2 files asked for could not be written)")
    c.append(Case("script-replay-full-disk-keeps-old-png-and-csv-writes-the-scene",
                  ["replay", str(SPHERE), "--size", "2560x1440", "--png", "{d}/p.png", "--voxels", "{d}/v.csv",
                   "--out", "{d}/s.pvox"],
                  setup=files(old("p.png"), old("v.csv")), fsize_kb=1280, message=both_fail,
                  mem_mb=REPLAY_MB, time_s=60, writes=["s.pvox"], keeps=["p.png", "v.csv"],
                  check=lambda d, r: magic(d / "s.pvox", PVOX)))
    # (The timeline's head sees less of the sphere: its PNG is small and written.)
    c.append(Case("timeline-replay-full-disk-keeps-old-csv-writes-png-and-scene",
                  ["replay", "{d}/paint.json", "--fps", "10", "--scene", str(SPHERE), "--size", "64x48",
                   "--png", "{d}/p.png", "--voxels", "{d}/v.csv", "--out", "{d}/s.pvox"],
                  setup=files(old("p.png"), old("v.csv")), fsize_kb=1280,
                  message=r"(?s)--voxels: [^\n]*v\.csv: writing failed: File too large.*"
                          r"1 file asked for could not be written",
                  mem_mb=REPLAY_MB, time_s=60, writes=["s.pvox", "p.png"], keeps=["v.csv"],
                  check=all_of(lambda d, r: magic(d / "s.pvox", PVOX), lambda d, r: magic(d / "p.png", PNG))))
    # A scene file on a full disk: `import` writes one without PoCL, so the limit can be small.
    c.append(Case("import-full-disk-keeps-the-old-scene-file",
                  ["import", "{d}/cube.obj", "--depth", "6", "--out", "{d}/s.pvox"],
                  setup=files(old("s.pvox"), cube_obj("cube.obj")), fsize_kb=1,
                  message=r"import: .*s\.pvox: writing failed: File too large", keeps=["s.pvox"]))

    # ---- 3. Outputs are checked before anything runs (and written each on its own, above) ------
    # Checked before anything runs: a missing folder, a folder, an empty name, a FIFO, a bad size.
    for label, args in (("script", ["replay", str(SPHERE)]), ("timeline", REPLAY)):
        c.append(Case(f"{label}-replay-missing-folder-refused-before-running",
                      args + ["--voxels", "{d}/v.csv", "--png", "{d}/no/such/folder/p.png"],
                      setup=files(), message=r"p\.png: --png: the folder .*no/such/folder does not exist",
                      mem_mb=REPLAY_MB, time_s=10,
                      check=lambda d, r: "it ran first" if "segments" in r.out else None))
        c.append(Case(f"{label}-replay-empty-out-name",
                      args + ["--voxels", "{d}/v.csv", "--out", ""],
                      setup=files(), message=r"--out: the file name is empty", mem_mb=REPLAY_MB, time_s=10))
        c.append(Case(f"{label}-replay-folder-as-output",
                      args + ["--out", "{d}/s.pvox", "--voxels", "{d}/v.csv"],
                      setup=files(folder("v.csv")), message=r"v\.csv: --voxels names a folder",
                      mem_mb=REPLAY_MB, time_s=10))
        c.append(Case(f"{label}-replay-fifo-as-output",
                      args + ["--png", "{d}/p.png"],
                      setup=files(fifo("p.png")), message=r"p\.png: --png names a FIFO",
                      mem_mb=REPLAY_MB, time_s=10))
    c.append(Case("script-replay-bad-size-refused-before-writing",
                  ["replay", str(SPHERE), "--voxels", "{d}/v.csv", "--png", "{d}/p.png", "--size", "0x0"],
                  setup=files(), message=r"--size", mem_mb=REPLAY_MB, time_s=10))
    c.append(Case("export-empty-out-name", ["export", "{d}/scene.pvox", "--out", ""],
                  setup=files(), message=r"export: --out: the file name is empty"))
    c.append(Case("export-missing-folder", ["export", "{d}/scene.pvox", "--out", "{d}/nowhere/model.glb"],
                  setup=files(), message=r"model\.glb: --out: the folder .*nowhere does not exist",
                  check=lambda d, r: "it exported first" if "layer" in r.out else None))
    c.append(Case("export-folder-as-output", ["export", "{d}/scene.pvox", "--out", "{d}/model.glb"],
                  setup=files(folder("model.glb")), message=r"model\.glb: --out names a folder"))
    c.append(Case("export-fifo-as-output", ["export", "{d}/scene.pvox", "--out", "{d}/model.glb"],
                  setup=files(fifo("model.glb")), message=r"model\.glb: --out names a FIFO", time_s=10))

    # ---- 5. Leftovers of interrupted writes are removed by the next write; fresh ones stay -----
    c.append(Case("export-removes-stale-temporaries", ["export", "{d}/scene.pvox", "--out", "{d}/model.glb"],
                  setup=files(old("model.glb"), temporary(".model.glb.tmp-123456", 3600),
                              temporary(".model.glb.tmp-654321", 0)),
                  exit=0, writes=["model.glb", r"\.model\.glb\.tmp-123456"],
                  check=all_of(absent(".model.glb.tmp-123456"), lambda d, r: magic(d / "model.glb", GLB))))
    c.append(Case("replay-removes-stale-temporaries",
                  ["replay", str(SPHERE), "--png", "{d}/p.png", "--voxels", "{d}/v.csv", "--out", "{d}/s.pvox"],
                  setup=files(temporary(".p.png.tmp-1", 7200), temporary(".v.csv.tmp-2", 7200),
                              temporary(".s.pvox.tmp-3", 7200), temporary(".s.pvox.tmp-4", 0)),
                  exit=0, mem_mb=REPLAY_MB,
                  writes=["p.png", "v.csv", "s.pvox", r"\.p\.png\.tmp-1", r"\.v\.csv\.tmp-2", r"\.s\.pvox\.tmp-3"],
                  check=absent(".p.png.tmp-1", ".v.csv.tmp-2", ".s.pvox.tmp-3")))

    # ---- 7. --recover needs a window or a headset; a recovery file that cannot be written fails -
    c.append(Case("recover-without-display-or-runtime", ["--recover"],
                  setup=files(old("home/PolyVox/recovery.pvox")),
                  message=r"--recover: .*needs the desktop window .* or an OpenXR runtime(.|\n)*recovery\.pvox",
                  keeps=["home/PolyVox/recovery.pvox"], time_s=10,
                  check=absent("demo.png")))
    # ~/PolyVox/recovery.pvox links to a drive that is not mounted: the link is followed, the
    # folder it names is missing, so the recovery file cannot be written at the end.
    c.append(Case("recovery-file-cannot-be-written-exits-non-zero",
                  REPLAY + ["--documents", "{d}/docs", "--autosave", "0"],
                  setup=files(folder("docs"), link("docs/recovery.pvox", "/nonexistent-drive/recovery.pvox")),
                  mem_mb=REPLAY_MB, exit=1,
                  message=r"the recovery file .*docs/recovery\.pvox could not be written: .*No such file or "
                          r"directory; the painting is not saved anywhere"))
    # One PoCL kernel cache for every case (as the tests use), so no case writes one under HOME
    # and no file size limit meets a kernel binary.
    for case in c:
        case.env.setdefault("POCL_CACHE_DIR", os.environ.get("POCL_CACHE_DIR", str(SOURCE / "build" / "pocl-cache")))
    return c
