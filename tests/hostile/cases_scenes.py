"""Hostile scene files (.pvox) for `export`, `render` and `replay` (issue 15, docs/scene-format.md).

The forged files are in tests/hostile/files (made once by a small program from the format's own
writer and then patched, checksums recomputed, so the reader's checks past the checksum are
reached):
  solid-root-depth20.pvox  a valid 271-byte scene: one layer whose root is SOLID at depth 20 (2^60
                           voxels). Export and render must work in memory that follows the surface.
  zstd-bomb.pvox           the layer table claims 64 M nodes and the NODE section is a zstd frame
                           that declares 3 GiB and holds one 48-byte block.
  escape-name.pvox         a layer named with terminal escape codes.
  not-utf8-name.pvox       a layer name that is not UTF-8.
  huge-voxels.pvox         3e38 m voxels (an export with infinite bounds).
The rest are made in each case's setup: special files, a sparse 1 GB file, truncations.
"""
import os
import shutil
import struct

from hostile import Case, HERE, gltf_valid

FILES = HERE / "files"
MEM_MB = 2048    # export of a 271-byte file, or a refusal: far below what the bugs reached
RENDER_MB = 4096  # render: PoCL, llvmpipe and the default Data Buffer (192 MiB)


def copy(name):
    def setup(d):
        shutil.copy(FILES / name, d / name)
    return setup


def no_escape(d, result):
    if "\x1b" in result.out or "\x07" in result.out:
        return "the terminal escape reached the output"
    return None


def glb_cube(d, result):
    path = d / "out.glb"
    if not path.exists():
        return "no out.glb"
    data = path.read_bytes()
    if data[:4] != b"glTF" or struct.unpack("<I", data[8:12])[0] != len(data):
        return "out.glb is not a whole GLB file"
    if "48 triangles" not in result.out:
        return "the solid cube was not exported as a cube (48 triangles at level 1)"
    return gltf_valid(path)


def fifo(name):
    def setup(d):
        os.mkfifo(d / name)
    return setup


def sparse_gigabyte(name):
    def setup(d):
        with open(d / name, "wb") as f:
            f.truncate(1 << 30)
    return setup


def truncated_sample(d):
    data = (HERE.parent.parent / "assets" / "scenes" / "v1-sample.pvox").read_bytes()
    (d / "short.pvox").write_bytes(data[: len(data) // 2])


def cases():
    out = "{d}/out.glb"
    return [
        Case("solid root at depth 20 exports as a cube", ["export", "{d}/solid-root-depth20.pvox", "-o", out],
             setup=copy("solid-root-depth20.pvox"), exit=0, writes=[r"out\.glb"], check=glb_cube,
             mem_mb=MEM_MB, time_s=10),
        Case("solid root at depth 20 renders", ["render", "--scene", "{d}/solid-root-depth20.pvox", "--out",
                                                "{d}/out.png", "--size", "160x100"],
             setup=copy("solid-root-depth20.pvox"), exit=0, writes=[r"out\.png"], mem_mb=RENDER_MB, time_s=30),
        Case("zstd frame declaring 3 GiB", ["export", "{d}/zstd-bomb.pvox", "-o", out],
             setup=copy("zstd-bomb.pvox"), message=r"zstd-bomb\.pvox: section 2 \(NODE\): the zstd frame ends",
             mem_mb=MEM_MB, time_s=10),
        Case("zstd frame declaring 3 GiB, rendered", ["render", "--scene", "{d}/zstd-bomb.pvox", "--out",
                                                      "{d}/out.png"],
             setup=copy("zstd-bomb.pvox"), message=r"zstd-bomb\.pvox: section 2 \(NODE\)", mem_mb=RENDER_MB),
        Case("layer name with terminal escapes", ["export", "{d}/escape-name.pvox", "-o", out],
             setup=copy("escape-name.pvox"), message=r"escape-name\.pvox: layer 0: the name holds a control character",
             check=no_escape, mem_mb=MEM_MB),
        Case("layer name that is not UTF-8", ["export", "{d}/not-utf8-name.pvox", "-o", out],
             setup=copy("not-utf8-name.pvox"), message=r"not-utf8-name\.pvox: layer 0: the name is not valid UTF-8",
             mem_mb=MEM_MB),
        Case("3e38 m voxels", ["export", "{d}/huge-voxels.pvox", "-o", out], setup=copy("huge-voxels.pvox"),
             message=r"huge-voxels\.pvox: layer 0 .*voxel size must be between", mem_mb=MEM_MB),
        Case("a FIFO as the scene to export", ["export", "{d}/pipe.pvox", "-o", out], setup=fifo("pipe.pvox"),
             message=r"pipe\.pvox: .*FIFO", mem_mb=MEM_MB, time_s=5),
        Case("a FIFO as the scene to render", ["render", "--scene", "{d}/pipe.pvox", "--out", "{d}/out.png"],
             setup=fifo("pipe.pvox"), message=r"pipe\.pvox: .*FIFO", mem_mb=RENDER_MB, time_s=15),
        Case("a folder as the scene", ["export", "{d}/folder.pvox", "-o", out],
             setup=lambda d: (d / "folder.pvox").mkdir(), message=r"folder\.pvox", mem_mb=MEM_MB),
        Case("a sparse 1 GB file that is not a scene", ["export", "{d}/big.pvox", "-o", out],
             setup=sparse_gigabyte("big.pvox"), message=r"big\.pvox: not a PolyVox scene file", mem_mb=MEM_MB,
             time_s=5),
        Case("a scene cut in half", ["export", "{d}/short.pvox", "-o", out], setup=truncated_sample,
             message=r"short\.pvox: .*truncated", mem_mb=MEM_MB),
        Case("an empty scene file", ["export", "{d}/empty.pvox", "-o", out],
             setup=lambda d: (d / "empty.pvox").write_bytes(b""),
             message=r"empty\.pvox: not a PolyVox scene file \(too short", mem_mb=MEM_MB),
    ]
