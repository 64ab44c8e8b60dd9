"""Hostile meshes for `polyvox import MESH --out SCENE.pvox` (issue 15, docs/export.md).

Every mesh is made here, in the case's setup: bad PLY indices, special files, a 200 k-vertex
polygon, a GLB header that lies, absurd coordinates, a depth that does not fit, truncated, empty
and garbage files, and the files a mesh refers to. A refusal is one line naming the file, exit 1,
in bounded time and memory, with nothing written (no scene, no temporary file). The good meshes
beside them (a cube, a 200 k-sided prism, the cube at depth 10) must still import within the same
kind of bounds, so the limits are not refusing everything.
"""
import math
import os
import struct

from hostile import Case

QUICK_S = 10
# A normal import (the cube at depth 8) runs in 256 MiB of address space and fails in 128; the
# refusals need no more. The cube at depth 10 (10.4 million nodes) needs 2.5 GiB and fails in 2.
MEM_MB = 1024
BIG_MEM_MB = 3584
OUT = "{d}/out.pvox"
WROTE_OUT = [r"out\.pvox"]

# ---- meshes ------------------------------------------------------------------------------

CUBE_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0), (0, 0, 1), (1, 0, 1), (0, 1, 1), (1, 1, 1)]
CUBE_Q = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
CUBE_T = [t for q in CUBE_Q for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]


def cube_obj(scale=1.0, extra=""):
    lines = [extra] if extra else []
    lines += ["v %r %r %r" % (x * scale, y * scale, z * scale) for x, y, z in CUBE_V]
    lines += ["f %d %d %d" % (a + 1, b + 1, c + 1) for a, b, c in CUBE_T]
    return "\n".join(lines) + "\n"


def huge_cube_obj():
    """The cube spanning -3e38..3e38: its extent overflows a float."""
    lines = ["v %r %r %r" % tuple(6e38 * c - 3e38 for c in v) for v in CUBE_V]
    lines += ["f %d %d %d" % (a + 1, b + 1, c + 1) for a, b, c in CUBE_T]
    return "\n".join(lines) + "\n"


def cube_ply(faces=CUBE_T):
    head = ["ply", "format ascii 1.0", "element vertex 8", "property float x", "property float y",
            "property float z", "element face %d" % len(faces), "property list uchar int vertex_indices",
            "end_header"]
    body = ["%g %g %g" % v for v in CUBE_V] + ["3 %d %d %d" % tuple(f) for f in faces]
    return "\n".join(head + body) + "\n"


def cube_ply_binary():
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
            "property float z\nelement face 12\nproperty list uchar int vertex_indices\nend_header\n").encode()
    body = b"".join(struct.pack("<3f", *v) for v in CUBE_V)
    body += b"".join(struct.pack("<B3i", 3, *f) for f in CUBE_T)
    return head + body


def cube_stl():
    tris = [[CUBE_V[i] for i in t] for t in CUBE_T]
    return b"\0" * 80 + struct.pack("<I", len(tris)) + b"".join(
        struct.pack("<12fH", 0, 0, 0, *a, *b, *c, 0) for a, b, c in tris)


def cube_glb(json_patch=None):
    """The cube as glTF 2 binary: 8 float positions, 36 uint16 indices."""
    import json
    positions = b"".join(struct.pack("<3f", *v) for v in CUBE_V)
    indices = b"".join(struct.pack("<3H", *t) for t in CUBE_T)
    binary = positions + indices
    doc = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": len(binary)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(positions)},
                        {"buffer": 0, "byteOffset": len(positions), "byteLength": len(indices)}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 1]},
                      {"bufferView": 1, "componentType": 5123, "count": 36, "type": "SCALAR"}],
    }
    if json_patch:
        json_patch(doc)
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    chunks = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(binary), 0x004E4942) + binary
    return b"glTF" + struct.pack("<II", 2, 12 + len(chunks)) + chunks


def prism_obj(sides):
    """A closed prism over a `sides`-gon: two polygons of `sides` vertices and `sides` quads."""
    lines = []
    for z in (0.0, 1.0):
        for k in range(sides):
            a = 2 * math.pi * k / sides
            lines.append("v %.7f %.7f %g" % (math.cos(a), math.sin(a), z))
    lines.append("f " + " ".join(str(k + 1) for k in reversed(range(sides))))
    lines.append("f " + " ".join(str(sides + k + 1) for k in range(sides)))
    for k in range(sides):
        n = (k + 1) % sides
        lines.append("f %d %d %d %d" % (k + 1, n + 1, sides + n + 1, sides + k + 1))
    return "\n".join(lines) + "\n"


def one_polygon_obj(sides):
    """One flat polygon of `sides` vertices: Assimp's triangulation was superlinear in it."""
    lines = ["v %.7f %.7f 0" % (math.cos(2 * math.pi * k / sides), math.sin(2 * math.pi * k / sides))
             for k in range(sides)]
    lines.append("f " + " ".join(str(k + 1) for k in range(sides)))
    return "\n".join(lines) + "\n"


def write(name, data):
    def setup(d):
        (d / name).write_bytes(data if isinstance(data, bytes) else data.encode())
    return setup


def both(*setups):
    def setup(d):
        for s in setups:
            s(d)
    return setup


def refused(name, mesh, message, setup, args=(), **kw):
    return Case(name=name, args=["import", mesh, "--out", OUT] + list(args), exit=1, message=message,
                setup=setup, time_s=kw.pop("time_s", QUICK_S), mem_mb=kw.pop("mem_mb", MEM_MB), **kw)


def imported(name, mesh, setup, args=(), **kw):
    return Case(name=name, args=["import", mesh, "--out", OUT] + list(args), exit=0,
                message=r"import: wrote .*out\.pvox", setup=setup, writes=WROTE_OUT,
                time_s=kw.pop("time_s", QUICK_S), mem_mb=kw.pop("mem_mb", MEM_MB), **kw)


def mkfifo(name):
    def setup(d):
        os.mkfifo(d / name)
    return setup


def mkdir(name):
    def setup(d):
        (d / name).mkdir()
    return setup


def cases():
    c = []
    # The good meshes: each format, and the bounds a real import stays in.
    c.append(imported("cube-obj", "{d}/cube.obj", write("cube.obj", cube_obj())))
    c.append(imported("cube-ply-ascii", "{d}/cube.ply", write("cube.ply", cube_ply())))
    c.append(imported("cube-ply-binary", "{d}/cube.ply", write("cube.ply", cube_ply_binary())))
    c.append(imported("cube-stl", "{d}/cube.stl", write("cube.stl", cube_stl())))
    c.append(imported("cube-glb", "{d}/cube.glb", write("cube.glb", cube_glb())))

    # Item 1: a face that names a vertex that does not exist (Assimp crashed: SIGSEGV).
    bad = [list(f) for f in CUBE_T]
    bad[3][1] = 99
    c.append(refused("ply-face-index-out-of-range", "{d}/bad.ply",
                     r"bad\.ply: .*(out of range|vertex 99)", write("bad.ply", cube_ply(bad))))
    bad_big = [list(f) for f in CUBE_T]
    bad_big[0][0] = 2000000000
    c.append(refused("ply-face-index-two-billion", "{d}/bad.ply",
                     r"bad\.ply: .*(out of range|vertex 2000000000)", write("bad.ply", cube_ply(bad_big))))

    # Item 2: special files as the mesh, and as a file the mesh refers to.
    c.append(refused("mesh-is-a-fifo", "{d}/pipe.obj", r"pipe\.obj: .*FIFO", mkfifo("pipe.obj")))
    c.append(refused("mesh-is-a-folder", "{d}/folder.obj", r"folder\.obj: .*folder", mkdir("folder.obj")))
    c.append(refused("mesh-is-dev-zero", "/dev/zero", r"/dev/zero: .*character device", None))
    c.append(refused("mesh-missing", "{d}/missing.obj", r"missing\.obj: .*No such file", None))
    c.append(refused("mtl-is-a-fifo", "{d}/cube.obj", r"cube\.obj: .*pipe\.mtl: .*FIFO",
                     both(write("cube.obj", cube_obj(extra="mtllib pipe.mtl")), mkfifo("pipe.mtl"))))

    # Item 3: pathological sizes and counts.
    # Polygons are split into fans (linear); Assimp's validation caps a face at 32767 indices.
    c.append(refused("one-polygon-200k-vertices", "{d}/polygon.obj",
                     r"polygon\.obj: .*200000, but the limit is 32767", write("polygon.obj", one_polygon_obj(200000)),
                     time_s=QUICK_S))
    c.append(refused("prism-200k-sided", "{d}/prism.obj", r"prism\.obj: .*200000, but the limit is 32767",
                     write("prism.obj", prism_obj(200000)), time_s=QUICK_S))
    c.append(imported("prism-30000-sided", "{d}/prism.obj", write("prism.obj", prism_obj(30000)),
                      args=["--depth", "7"]))
    c.append(refused("glb-22-bytes-claiming-4gb", "{d}/lying.glb",
                     r"lying\.glb: the GLB header says the file is 4294967295 bytes, but it has 22",
                     write("lying.glb", b"glTF" + struct.pack("<II", 2, 0xFFFFFFFF) + b"\0" * 10)))
    c.append(refused("glb-json-chunk-too-long", "{d}/chunk.glb", r"chunk\.glb: the GLB JSON chunk says",
                     write("chunk.glb", b"glTF" + struct.pack("<IIII", 2, 28, 0x7FFFFFFF, 0x4E4F534A) + b"{}      ")))

    def lying_accessor(doc):
        doc["accessors"][0]["count"] = 1000000
    c.append(refused("glb-accessor-beyond-its-view", "{d}/acc.glb", r"acc\.glb: /accessors/0: 1000000 elements of 12 bytes .* do not fit",
                     write("acc.glb", cube_glb(lying_accessor))))

    def cyclic_nodes(doc):
        doc["nodes"] = [{"mesh": 0, "children": [1]}, {"children": [0]}]
    c.append(refused("glb-node-cycle", "{d}/cycle.glb", r"cycle\.glb: /nodes/.*(parent|cycle)",
                     write("cycle.glb", cube_glb(cyclic_nodes))))

    c.append(refused("gltf-json-nested-100k-deep", "{d}/deep.gltf", r"deep\.gltf: the glTF JSON nests deeper",
                     write("deep.gltf", '{"asset":{"version":"2.0"},"extras":' + "[" * 100000 + "]" * 100000 + "}")))
    c.append(refused("ply-header-claims-a-billion-vertices", "{d}/claims.ply",
                     r'claims\.ply: the PLY body ends inside element "vertex" \d+ of 1000000000',
                     write("claims.ply", cube_ply().replace("element vertex 8", "element vertex 1000000000"))))
    # Found by tests/fuzz/mesh_import_fuzz.cpp: Assimp's PLY reader loops on a header line that
    # only starts with "end_header".
    c.append(refused("ply-end-header-typo", "{d}/typo.ply",
                     r'typo\.ply: PLY header line 9: "end_header~" is not a PLY header keyword',
                     write("typo.ply", cube_ply().replace("end_header", "end_header~"))))
    c.append(refused("ply-binary-list-of-4-billion", "{d}/list.ply", r'list\.ply: the PLY body ends inside element "face" 0',
                     write("list.ply", cube_ply_binary()[:-12 * 13] + struct.pack("<BI", 0xFF, 0) + b"\xff\xff\xff\xff")))
    c.append(refused("stl-count-beyond-the-file", "{d}/count.stl",
                     r"count\.stl: the binary STL header declares 4294967295 triangles",
                     write("count.stl", b"\0" * 80 + struct.pack("<I", 0xFFFFFFFF) + b"\0" * 100)))

    # The import's options (units, scale, up axis, voxel size, fill rule): a bad value is refused
    # before the mesh is read, naming the option, the value and what it takes.
    for name, args, message in [
        ("units-unknown", ["--units", "furlong"], r"--units: furlong not in \{mm,cm,m,in\}"),
        ("scale-zero", ["--scale", "0"], r"--scale: must be a number > 0, not 0"),
        ("scale-nan", ["--scale", "nan"], r"--scale: must be a number > 0, not nan"),
        ("scale-not-a-number", ["--scale", "2m"], r'--scale: must be a number > 0, not "2m"'),
        ("up-axis-unknown", ["--up", "x"], r"--up: x not in \{y,z\}"),
        ("voxel-size-negative", ["--voxel-size", "-1"], r"--voxel-size: must be a number > 0, not -1"),
        ("fill-rule-unknown", ["--fill", "odd"], r"--fill: odd not in \{nonzero,evenodd\}"),
    ]:
        c.append(Case(name="option-" + name, args=["import", "{d}/cube.obj", "--out", OUT] + args, exit=105,
                      message=message, setup=write("cube.obj", cube_obj()), time_s=QUICK_S, mem_mb=MEM_MB))
    # Values that parse but make no sense for this mesh: refused with what would work.
    c.append(refused("voxel-size-a-nanometre", "{d}/cube.obj",
                     r"cube\.obj: at a voxel of .* the mesh \(1 m across\) is \d+ voxels across; .*use --voxel-size",
                     write("cube.obj", cube_obj()), args=["--voxel-size", "1e-9"], time_s=QUICK_S))
    c.append(refused("scale-a-million-million", "{d}/cube.obj", r"cube\.obj: the scale .* is outside",
                     write("cube.obj", cube_obj()), args=["--scale", "1e12"], time_s=QUICK_S))
    c.append(Case(name="depth-and-voxel-size-together",
                  args=["import", "{d}/cube.obj", "--out", OUT, "--depth", "8", "--voxel-size", "0.01"], exit=108,
                  message=r"--depth excludes --voxel-size", setup=write("cube.obj", cube_obj()), time_s=QUICK_S,
                  mem_mb=MEM_MB))
    # A Z-up millimetre cube imports at its real size (the option is applied, not only accepted).
    c.append(imported("cube-in-millimetres-z-up", "{d}/cube.obj", write("cube.obj", cube_obj(scale=40.0)),
                      args=["--units", "mm", "--up", "z", "--depth", "6"]))

    # Item 4: a depth whose tree would not fit is refused at once, saying which depth would.
    c.append(refused("cube-depth-12-does-not-fit", "{d}/cube.obj",
                     r"cube\.obj: depth 12 needs about .* nodes .*; the limit is .*: use --depth 1[01] or less",
                     write("cube.obj", cube_obj()), args=["--depth", "12"]))
    c.append(refused("cube-depth-11-does-not-fit", "{d}/cube.obj",
                     r"cube\.obj: depth 11 needs about .*: use --depth 10 or less",
                     write("cube.obj", cube_obj()), args=["--depth", "11"]))
    # The deepest import that fits. Under AddressSanitizer (hostile.py --asan) it runs at depth 9:
    # the same code, an eighth of the work (depth 10 takes three minutes there).
    deepest = "9" if os.environ.get("POLYVOX_HOSTILE_ASAN") else "10"
    c.append(imported("cube-depth-10-fits", "{d}/cube.obj", write("cube.obj", cube_obj()),
                      args=["--depth", deepest], time_s=60, mem_mb=BIG_MEM_MB))
    c.append(Case(name="depth-1-refused", args=["import", "{d}/cube.obj", "--out", OUT, "--depth", "1"], exit=105,
                  message=r"--depth", setup=write("cube.obj", cube_obj()), time_s=QUICK_S, mem_mb=MEM_MB))

    # Item 5: absurd coordinates.
    c.append(refused("cube-spanning-3e38", "{d}/huge.obj", r"huge\.obj: triangle 0 has the vertex .*outside \+-1e\+09",
                     write("huge.obj", huge_cube_obj())))
    c.append(refused("vertex-nan", "{d}/nan.obj", r"nan\.obj: triangle 0 has a NaN or infinite vertex \(nan, ",
                     write("nan.obj", cube_obj().replace("v 0.0 0.0 0.0", "v nan 0.0 0.0"))))
    c.append(refused("cube-a-nanometre-small", "{d}/tiny.obj", r"tiny\.obj: the mesh is 1e-12 across",
                     write("tiny.obj", cube_obj(scale=1e-12))))

    # Truncated, empty and garbage files.
    c.append(refused("ply-binary-truncated", "{d}/cut.ply", r"cut\.ply: the PLY body ends inside element \"face\"",
                     write("cut.ply", cube_ply_binary()[:-7])))
    c.append(refused("ply-ascii-truncated", "{d}/cut.ply", r"cut\.ply: the PLY body ends inside element \"face\"",
                     write("cut.ply", cube_ply()[:-9])))
    c.append(refused("glb-truncated", "{d}/cut.glb", r"cut\.glb: the GLB header says the file is",
                     write("cut.glb", cube_glb()[:-5])))
    c.append(refused("stl-truncated", "{d}/cut.stl", r"cut\.stl: the binary STL header declares 12 triangles",
                     write("cut.stl", cube_stl()[:-3])))
    c.append(refused("empty-obj", "{d}/empty.obj", r"empty\.obj: the file is empty", write("empty.obj", b"")))
    c.append(refused("garbage-obj", "{d}/garbage.obj", r"garbage\.obj: byte \d+ is NUL: an OBJ file is text",
                     write("garbage.obj", bytes((i * 7919 + 13) % 256 for i in range(4096)))))
    c.append(refused("text-garbage-obj", "{d}/words.obj", r"words\.obj: (the file holds no mesh|Assimp)",
                     write("words.obj", "this is not a mesh at all\n" * 100)))
    c.append(refused("unknown-extension", "{d}/cube.fbx", r"cube\.fbx: \.fbx is not a mesh format import reads",
                     write("cube.fbx", cube_obj())))

    # The output: checked before any work, and never the mesh itself.
    c.append(Case(name="out-is-the-mesh", args=["import", "{d}/cube.obj", "--out", "{d}/cube.obj"], exit=1,
                  message=r"--out: .*cube\.obj is the mesh being imported", setup=write("cube.obj", cube_obj()),
                  keeps=["cube.obj"], time_s=QUICK_S, mem_mb=MEM_MB))
    c.append(Case(name="out-folder-missing", args=["import", "{d}/cube.obj", "--out", "{d}/no/such/out.pvox"], exit=1,
                  message=r"no/such/out\.pvox: --out: the folder .* does not exist", setup=write("cube.obj", cube_obj()),
                  time_s=QUICK_S, mem_mb=MEM_MB))
    return c
