"""Hostile stroke scripts (docs/replay.md) and input timelines (docs/xr.md) for `polyvox replay`.

Every case is one bad file: the replay must exit non-zero (1: the file cannot be read; 2: a
command was refused) with one line naming the file and the JSON pointer of the bad value (or the
line and column of a syntax error), quickly, in bounded memory, and write nothing.
"""
import json
import os

from hostile import Case

# Unknown fields, wrong types, numbers out of range: the reader refuses them before any device
# is opened, so these cases need neither much time nor much memory.
QUICK_S = 10
MEM_MB = 3072
# The few cases that reach the Engine (PoCL) may write the device caches under HOME.
CACHES = [r"home/\.cache/.*"]


def script(commands, **top):
    doc = {"polyvox_replay": 1}
    doc.update(top)
    doc["commands"] = commands
    return doc


LAYER = {"new_layer": {"name": "Canvas", "position": [0, 0, 0], "voxel_size": 0.01, "depth": 6}}
BRUSH = {"brush": {"tool": "add", "size": 0.05}}


def writes_json(doc, name="bad.json"):
    def setup(d):
        (d / name).write_text(doc if isinstance(doc, str) else json.dumps(doc))
    return setup


def bad_script(name, doc, pointer, expect, exit_status=1, **kw):
    """A script whose reading fails at `pointer`, with a message matching `expect`."""
    return Case(name=name, args=["replay", "{d}/bad.json"], setup=writes_json(doc), exit=exit_status,
                message=r"bad\.json: " + pointer + r": " + expect, time_s=kw.pop("time_s", QUICK_S),
                mem_mb=kw.pop("mem_mb", MEM_MB), **kw)


def timeline(keys, **top):
    doc = dict(top)
    doc["keys"] = keys
    return doc


def one_error_line_per_stroke(d, result):
    lines = [l for l in result.out.splitlines() if l.startswith("error:")]
    if len(lines) != 1:
        return f"{len(lines)} error lines for one stroke, not 1"
    voxels = (d / "voxels.csv").read_text().splitlines() if (d / "voxels.csv").exists() else []
    if len(voxels) < 10:
        return f"the good stroke after the refused one was not kept ({len(voxels)} lines of voxels)"
    return None


def no_escape_codes(d, result):
    if "\x1b" in result.out:
        return "the output holds a raw ESC (a terminal escape code from the file)"
    return None


def big_script(d):
    # A valid script padded past the 16 MiB limit with whitespace: refused by its size, unread.
    with open(d / "bad.json", "w") as f:
        f.write('{"polyvox_replay": 1, "commands": []' + " " * (17 << 20) + "}")


def fifo(d):
    os.mkfifo(d / "bad.json")


def cases():
    c = []
    # Item 1: unknown fields are errors, with the pointer of the field.
    c.append(bad_script("unknown-brush-field-sise", script([LAYER, {"brush": {"tool": "add", "sise": 0.1}}]),
                        r"/commands/1/brush/sise", r'unknown field "sise"'))
    c.append(bad_script("unknown-layer-field-dept", script([{"new_layer": {"dept": 7}}]),
                        r"/commands/0/new_layer/dept", r'unknown field "dept"'))
    c.append(bad_script("misplaced-colour-in-stroke",
                        script([LAYER, BRUSH, {"stroke": {"points": [[0.3, 0.3, 0.3]], "colour": [1, 0, 0, 1]}}]),
                        r"/commands/2/stroke/colour", r'unknown field "colour"'))
    c.append(bad_script("unknown-memory-field", script([], memory={"capacity": 1024}),
                        r"/memory/capacity", r'unknown field "capacity"'))
    c.append(bad_script("new-layer-is-a-number", script([{"new_layer": 5}]),
                        r"/commands/0/new_layer", r"must be an object, not a number"))
    c.append(bad_script("layer-name-is-a-number", script([{"new_layer": {"name": 5}}]),
                        r"/commands/0/new_layer/name", r"must be a string, not 5"))
    c.append(bad_script("about-is-deeply-nested",
                        '{"polyvox_replay": 1, "about": ' + "[" * 50000 + "]" * 50000 + ', "commands": []}',
                        r"/about", r"must be a string, not an array"))
    c.append(bad_script("mirror-point-without-normal", script([LAYER, {"mirror": {"layer": 0, "point": [1, 2, 3]}}]),
                        r"/commands/1/mirror/point", r"a mirror's point needs a \"normal\""))
    c.append(bad_script("tool-with-a-path", script([LAYER, {"brush": {"tool": "../../../etc/passwd"}}]),
                        r"/commands/1/brush/tool", r"must be a tool name"))
    c.append(Case(name="escape-codes-in-a-key", args=["replay", "{d}/bad.json"],
                  setup=writes_json('{"polyvox_replay": 1, "\\u001b[2J\\u001b[31m": 1, "commands": []}'),
                  exit=1, message=r"bad\.json: /\\x1B\[2J\\x1B\[31m: unknown field", time_s=QUICK_S,
                  mem_mb=MEM_MB, check=no_escape_codes))

    # Item 2: every number checked (integer, range, finite) before it is converted.
    c.append(bad_script("depth-minus-one", script([{"new_layer": {"depth": -1}}]),
                        r"/commands/0/new_layer/depth", r"must be an integer from 1 to 20, not -1"))
    c.append(bad_script("depth-one-and-a-half", script([{"new_layer": {"depth": 1.5}}]),
                        r"/commands/0/new_layer/depth", r"must be an integer from 1 to 20, not 1\.5"))
    c.append(bad_script("capacity-two-to-the-forty", script([], memory={"capacity_nodes": 1 << 40}),
                        r"/memory/capacity_nodes", r"must be an integer from 0 to 4294967294, not 1099511627776"))
    c.append(bad_script("capacity-1e30", script([], memory={"max_capacity_nodes": 1e30}),
                        r"/memory/max_capacity_nodes", r"must be an integer from 0 to 4294967294, not 1e30"))
    c.append(bad_script("select-two-to-the-32", script([LAYER, {"select": 4294967296}]),
                        r"/commands/1/select", r"must be an integer from 0 to 65535, not 4294967296"))
    c.append(bad_script("brush-size-1e308", script([LAYER, {"brush": {"size": 1e308}}]),
                        r"/commands/1/brush/size", r"must be a number >= 0\.0001 and <= 10, not 1e308$"))
    c.append(bad_script("brush-size-1e-9", script([LAYER, {"brush": {"size": 1e-9}},
                                                   {"stroke": {"points": [[0, 0, 0], [0.6, 0.6, 0.6]] * 50}}]),
                        r"/commands/1/brush/size", r"must be a number >= 0\.0001 and <= 10, not 1e-9"))
    c.append(bad_script("colour-above-one", script([LAYER, {"brush": {"colour": [2, 0, 0, 1]}}]),
                        r"/commands/1/brush/colour/0", r"must be a number >= 0 and <= 1, not 2"))
    c.append(bad_script("position-beyond-float", script([{"new_layer": {"position": [1e39, 0, 0]}}]),
                        r"/commands/0/new_layer/position/0", r"must be a number >= -10000 and <= 10000, not 1e39"))
    c.append(bad_script("voxel-size-3e38", script([{"new_layer": {"voxel_size": 3e38}}]),
                        r"/commands/0/new_layer/voxel_size", r"must be a number >= 1e-6 and <= 100, not 3e38"))
    c.append(bad_script("quaternion-far-from-unit", script([{"new_layer": {"orientation": [2, 0, 0, 0]}}]),
                        r"/commands/0/new_layer/orientation", r"is not a unit quaternion \(length 2\)"))
    c.append(bad_script("stroke-weight-nine", script([LAYER, BRUSH, {"stroke": {"points": [[0, 0, 0]], "weight": 9}}]),
                        r"/commands/2/stroke/weight", r"must be a number >= 0 and <= 1, not 9"))

    # Item 3: errors that name the place: syntax by line and column, and what the file lacks.
    c.append(Case(name="syntax-error-line-and-column", args=["replay", "{d}/bad.json"],
                  setup=writes_json('{"polyvox_replay": 1,\n "commands": [\n  {"stroke": }\n ]}'), exit=1,
                  message=r"bad\.json: not JSON at line 3, column 14: ", time_s=QUICK_S, mem_mb=MEM_MB))
    c.append(Case(name="no-version-field", args=["replay", "{d}/bad.json"],
                  setup=writes_json({"commands": [LAYER]}), exit=1,
                  message=r'bad\.json: .*no "polyvox_replay" version field', time_s=QUICK_S, mem_mb=MEM_MB))
    c.append(Case(name="neither-script-nor-timeline", args=["replay", "{d}/bad.json"],
                  setup=writes_json({"strokes": []}), exit=1,
                  message=r'bad\.json: neither a stroke script .*"polyvox_replay".* nor an input timeline .*"keys"',
                  time_s=QUICK_S, mem_mb=MEM_MB))

    # Item 6: the file's size and the counts are bounded; special files are refused unopened.
    c.append(Case(name="script-over-16-mib", args=["replay", "{d}/bad.json"], setup=big_script, exit=1,
                  message=r"bad\.json: .* is 17825\d\d\d bytes; the limit is 16777216 bytes", time_s=QUICK_S,
                  mem_mb=MEM_MB))
    c.append(Case(name="script-is-a-fifo", args=["replay", "{d}/bad.json"], setup=fifo, exit=1,
                  message=r"bad\.json: .*is a FIFO, not a regular file", time_s=QUICK_S, mem_mb=MEM_MB))
    c.append(bad_script("too-many-commands", script([LAYER] + [{"select": 0}] * 100000),
                        r"/commands", r"must hold 0 to 100000 elements, not 100001"))
    c.append(bad_script("too-many-points", script([LAYER, BRUSH, {"stroke": {"points": [[0.1, 0.1, 0.1]] * 100001}}]),
                        r"/commands/2/stroke/points", r"must hold 1 to 100000 elements, not 100001"))
    # 20 000 steps of 65 pieces each: 1.3 million segments, more than a script may hold.
    c.append(bad_script("too-many-segments",
                        script([LAYER, {"brush": {"size": 0.0002}},
                                {"stroke": {"points": [[0.1 + 0.0065 * (i % 2), 0.1, 0.1] for i in range(20000)]}}]),
                        r"/commands/2/stroke/points", r"with this stroke the script makes more than 1048576 segments",
                        time_s=20, mem_mb=MEM_MB))

    # Item 7: a stroke the Engine refuses (into a layer that is not there) is one error line,
    # not one per segment (it was 21 lines for this one), and the good stroke after it is kept.
    outside = script([LAYER, {"brush": {"tool": "add", "size": 0.02}},
                      {"stroke": {"layer": 3, "points": [[0.1, 0.1, 0.1], [0.1, 0.1, 0.2], [0.1, 0.2, 0.2]]}},
                      {"stroke": {"points": [[0.3, 0.3, 0.3], [0.3, 0.3, 0.5]]}}])
    c.append(Case(name="stroke-outside-its-layer-one-line", args=["replay", "{d}/outside.json", "--voxels",
                                                                  "{d}/voxels.csv"],
                  setup=writes_json(outside, "outside.json"), exit=2,
                  message=r"^error: .*outside\.json: /commands/2 \(stroke\): 21 of 21 segments refused, the first: "
                          r"paint: there is no layer 3$",
                  time_s=60, mem_mb=4096, writes=CACHES + ["voxels.csv"], check=one_error_line_per_stroke))

    # Item 4: input timelines: times finite, non-negative, increasing, at most an hour.
    c.append(bad_script("timeline-key-at-a-million-seconds", timeline([{"t": 0}, {"t": 1e6}]),
                        r"/keys/1/t", r"must be a number >= 0 and <= 3600, not 1e6"))
    c.append(bad_script("timeline-key-at-1e12", timeline([{"t": 0}, {"t": 1e12}]),
                        r"/keys/1/t", r"must be a number >= 0 and <= 3600, not 1e12"))
    c.append(bad_script("timeline-negative-time", timeline([{"t": -0.5}, {"t": 1}]),
                        r"/keys/0/t", r"must be a number >= 0 and <= 3600, not -0\.5"))
    c.append(bad_script("timeline-time-is-a-string", timeline([{"t": "1"}]),
                        r"/keys/0/t", r'must be a number >= 0 and <= 3600, not "1"'))
    c.append(bad_script("timeline-trigger-five", timeline([{"t": 0, "right": {"trigger": 5}}]),
                        r"/keys/0/right/trigger", r"must be a number >= 0 and <= 1, not 5"))
    c.append(bad_script("timeline-misspelt-trigger", timeline([{"t": 0, "right": {"triger": 1}}]),
                        r"/keys/0/right/triger", r'unknown field "triger"'))
    c.append(bad_script("timeline-quaternion-far-from-unit", timeline([{"t": 0, "head": {"q": [0, 0, 0, 2]}}]),
                        r"/keys/0/head/q", r"is not a unit quaternion \(length 2\)"))
    c.append(bad_script("timeline-position-beyond-float", timeline([{"t": 0, "head": {"p": [0, 1e39, 0]}}]),
                        r"/keys/0/head/p/1", r"must be a number >= -10000 and <= 10000, not 1e39"))
    c.append(bad_script("timeline-too-many-keys", timeline([{"t": i * 0.01} for i in range(100001)]),
                        r"/keys", r"must hold 1 to 100000 elements, not 100001"))
    c.append(Case(name="timeline-syntax-error", args=["replay", "{d}/bad.json"],
                  setup=writes_json('{"keys": [\n {"t": 0},\n {"t": 1,}\n]}'), exit=1,
                  message=r"bad\.json: not JSON at line 3, column 10: ", time_s=QUICK_S, mem_mb=MEM_MB))
    return c
