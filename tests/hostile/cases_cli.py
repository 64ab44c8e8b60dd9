"""Hostile command-line values: `polyvox replay --fps/--frames/--size/--camera` and `polyvox
render --camera/--size/--brush/--select`.

Each value is checked before any work starts (no device opened, nothing painted, nothing written),
and refused with one line naming the option, what it must be and what it was.
"""
import json

from hostile import Case

QUICK_S = 10
MEM_MB = 3072
# Cases that open the devices (a --select checked against the scene) may write their caches.
CACHES = [r"home/\.cache/.*"]
DEMO = "{src}/assets/strokes/demo.json"
# The quickest scene: a bad value must be refused before it is made, so that before the fix the
# blank picture was written (exit 0) rather than the case timing out while painting.
TIMELINE = "{src}/assets/input/crash-strokes.json"


def option_case(name, args, message, **kw):
    return Case(name=name, args=args, exit=kw.pop("exit", 1), message=message, time_s=kw.pop("time_s", QUICK_S),
                mem_mb=kw.pop("mem_mb", MEM_MB), **kw)


def cases():
    c = []
    # Item 4: rates and frame counts.
    c.append(option_case("replay-fps-1e30", ["replay", TIMELINE, "--fps", "1e30"],
                         r"--fps: must be a number >= 0\.01 and <= 1000, not 1e30"))
    c.append(option_case("replay-fps-nan", ["replay", TIMELINE, "--fps", "nan"], r"--fps: .*not nan"))
    c.append(option_case("replay-fps-inf", ["replay", TIMELINE, "--fps", "inf"], r"--fps: .*not inf"))
    c.append(option_case("replay-frames-two-billion", ["replay", TIMELINE, "--frames", "2000000000"],
                         r"--frames: must be an integer from 0 to 3600000, not 2000000000"))
    # Item 5 (replay's share): the image's values before the painting is made.
    c.append(option_case("replay-size-0x0-writes-nothing",
                         ["replay", DEMO, "--voxels", "{d}/v.csv", "--png", "{d}/p.png", "--size", "0x0"],
                         r"--size: the width and height must be 1 to 16384, not 0x0"))
    c.append(option_case("replay-camera-nan-writes-nothing",
                         ["replay", DEMO, "--voxels", "{d}/v.csv", "--png", "{d}/p.png", "--camera",
                          "nan,0,0,0,0,0"], r"--camera: the eye's x must be a number >= -1e6 and <= 1e6, not nan"))
    # Item 5: render's camera, size, brush and selection.
    c.append(option_case("render-camera-nan", ["render", "--scene", "builtin:voxel", "--camera", "nan,1,2,0,1,0"],
                         r"--camera: the eye's x must be a number >= -1e6 and <= 1e6, not nan"))
    c.append(option_case("render-camera-1e30", ["render", "--scene", "builtin:voxel", "--camera", "1e30,1,2,0,1,0"],
                         r"--camera: the eye's x must be a number >= -1e6 and <= 1e6, not 1e30"))
    c.append(option_case("render-camera-eye-is-target", ["render", "--scene", "builtin:voxel", "--camera", "1,1,1,1,1,1"],
                         r"--camera: the eye and the target are the same point"))
    c.append(option_case("render-camera-fov-0", ["render", "--scene", "builtin:voxel", "--camera", "0,1,3,0,1,0,0"],
                         r"--camera: the field of view must be a number >= 0\.1 and <= 179 degrees, not 0"))
    c.append(option_case("render-camera-fov-180", ["render", "--scene", "builtin:voxel", "--camera", "0,1,3,0,1,0,180"],
                         r"--camera: the field of view must be a number >= 0\.1 and <= 179 degrees, not 180"))
    c.append(option_case("render-size-0x0", ["render", "--scene", "builtin:voxel", "--size", "0x0"],
                         r"--size: the width and height must be 1 to 16384, not 0x0"))
    c.append(option_case("render-size-trailing-junk", ["render", "--scene", "builtin:voxel", "--size", "64x48abc"],
                         r'--size: must be WxH \(e\.g\. 960x540\), not "64x48abc"'))
    c.append(option_case("render-size-too-many-pixels", ["render", "--scene", "builtin:voxel", "--size", "16384x16384"],
                         r"--size: 16384x16384 is 268435456 pixels; at most 33554432"))
    c.append(option_case("render-stereo-too-many-pixels", ["render", "--scene", "builtin:voxel", "--stereo", "--size", "8192x4096"],
                         r"--size: 8192x4096 with --stereo is 67108864 pixels; at most 33554432"))
    c.append(option_case("render-brush-nan-diameter", ["render", "--scene", "builtin:voxel", "--brush", "0,1,0,nan"],
                         r"--brush: the diameter must be a number > 0 and <= 10, not nan"))
    c.append(option_case("render-brush-negative-diameter", ["render", "--scene", "builtin:voxel", "--brush", "0,1,0,-1"],
                         r"--brush: the diameter must be a number > 0 and <= 10, not -1"))
    c.append(option_case("render-brush-colour-out-of-range", ["render", "--scene", "builtin:voxel", "--brush", "0,1,0,0.1,2,0,0"],
                         r"--brush: the colour's red must be a number >= 0 and <= 1, not 2"))
    c.append(option_case("render-select-negative", ["render", "--scene", "builtin:voxel", "--select", "-5"],
                         r"--select: must be -1 \(none\) or an SVO of the scene, not -5"))
    c.append(option_case("render-select-past-the-scene", ["render", "--scene", "builtin:voxel", "--select", "7"],
                         r"--select: the scene has 1 SVO \(0 to 0\), not 7", time_s=60, mem_mb=4096,
                         writes=CACHES))
    # A count that must be positive says so (CLI11's own check printed a range up to 1.8e308).
    c.append(option_case("info-heap-sets-zero", ["--info", "--heap-sets", "0"],
                         r"--heap-sets: must be a number > 0, not 0", exit=105))
    return c
