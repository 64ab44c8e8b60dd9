#!/usr/bin/python3
"""The painting half of the XR end-to-end test (issues 8 and 18): the voxels polyvox wrote on exit
(--voxels) lie along the path the scripted right controller's brush tip took while its trigger
was held, as polyvox's own input log recorded it, taken into the world as the grips had placed it
then, within the brush radius and a voxel; every stroke's mirrored copy is there too; and a stroke
undone with the controller's shortcut is gone.

Usage: e2e_paint_check.py [--expect-undo] INPUT_LOG VOXELS_CSV APP_LOG
The scene is assets/strokes/sphere-mirror.json: one layer of 1 cm voxels holding a ball of radius
0.45 m at the layer's centre (voxel 64, 64, 64), mirrored across the layer's plane i = 64, and a
5 cm brush. Where the world was when each frame painted comes from the app's log ("polyvox: frame
N: the world at scale S position x y z orientation w x y z", printed when a grab of the world ends
and applying from that frame on: a grab moves the world on the frames before its release); the layer's transform from its last "polyvox: layer 0
position ... orientation w x y z voxel_size ..." line. Painted voxels are the ones outside the ball.
A stroke is undone when the right trackpad is clicked on its left side (x < -0.5) after it and
before the next stroke; --expect-undo fails the check when no stroke was."""
import json
import math
import sys

BALL_CENTRE_VOXELS, BALL_RADIUS_VOXELS = (64.0, 64.0, 64.0), 45.0
MIRROR_I = 64.0         # the scene's mirror plane, in the layer's voxels
TIP_OFFSET = 0.06       # the tip, ahead of the aim pose (ControlSettings::tip_offset)
BRUSH_RADIUS = 0.025    # half the scene's brush size, at the hand (stage metres)


def rotate(q, v):
    x, y, z, w = q
    # v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
    ux = (y * v[2] - z * v[1], z * v[0] - x * v[2], x * v[1] - y * v[0])
    uux = (y * ux[2] - z * ux[1], z * ux[0] - x * ux[2], x * ux[1] - y * ux[0])
    return tuple(v[i] + 2 * w * ux[i] + 2 * uux[i] for i in range(3))


def distance_to_segment(p, a, b):
    ab = [b[i] - a[i] for i in range(3)]
    ap = [p[i] - a[i] for i in range(3)]
    denom = sum(c * c for c in ab)
    t = 0.0 if denom == 0 else max(0.0, min(1.0, sum(ap[i] * ab[i] for i in range(3)) / denom))
    return math.dist(p, [a[i] + t * ab[i] for i in range(3)])


def conjugate(q):
    x, y, z, w = q
    return (-x, -y, -z, w)


def layer_transform(app_log):
    found = None
    for line in open(app_log):
        if line.startswith("polyvox: layer 0 position"):
            f = line.split()
            position = tuple(float(x) for x in f[4:7])
            w, x, y, z = (float(v) for v in f[8:12])
            found = position, (x, y, z, w), float(f[13])
    if found is None:
        sys.exit(f"e2e_paint_check: {app_log} does not say where layer 0 is")
    return found


def navigations(app_log):
    """[(frame, scale, position, orientation xyzw)], in frame order: where the world is from
    `frame` on (the first entry: where it starts)."""
    out = [(-1, 1.0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))]
    for line in open(app_log):
        if line.startswith("polyvox: frame ") and ": the world at scale " in line:
            f = line.replace(":", " ").split()
            # polyvox frame N the world at scale S position x y z orientation w x y z
            frame, scale = int(f[2]), float(f[7])
            position = tuple(float(v) for v in f[9:12])
            w, x, y, z = (float(v) for v in f[13:17])
            out.append((frame, scale, position, (x, y, z, w)))
    return out


def world_point(nav, p):
    """p_world = R^-1 (p_stage - t) / s."""
    _, scale, t, q = nav
    local = rotate(conjugate(q), tuple(p[i] - t[i] for i in range(3)))
    return tuple(c / scale for c in local)


def main(log_path, voxels_path, app_log, expect_undo):
    corner, orientation, voxel = layer_transform(app_log)
    navs = navigations(app_log)
    strokes, current, undone = [], None, 0
    for line in open(log_path):
        frame = json.loads(line)
        right = frame["right"]
        painting = frame.get("focused") and right.get("aim_valid") and right["stroke"] in ("begin", "continue", "resume")
        if painting:
            nav = [n for n in navs if n[0] <= frame["frame"]][-1]
            tip = [right["aim"]["p"][i] + d for i, d in enumerate(rotate(right["aim"]["q"], (0.0, 0.0, -TIP_OFFSET)))]
            if current is None:
                current = {"tips": [], "radius": BRUSH_RADIUS / nav[1], "undone": False}
            current["tips"].append(world_point(nav, tip))
            continue
        if current is not None:
            strokes.append(current)
            current = None
        if (strokes and not strokes[-1]["undone"] and frame.get("focused") and right.get("trackpad_click")
                and right.get("trackpad", [0, 0])[0] < -0.5):
            strokes[-1]["undone"] = True
            undone += 1
    if current is not None:
        strokes.append(current)
    if not strokes:
        sys.exit("e2e_paint_check: the input log has no frame where the right hand was painting")
    if expect_undo and undone == 0:
        sys.exit("e2e_paint_check: no stroke was undone with the controller's shortcut (the right trackpad's left side)")

    def to_layer(p):  # world -> the layer's voxel coordinates
        local = rotate(conjugate(orientation), tuple(p[i] - corner[i] for i in range(3)))
        return tuple(c / voxel for c in local)

    def to_world(v):
        turned = rotate(orientation, tuple(voxel * c for c in v))
        return tuple(corner[n] + turned[n] for n in range(3))

    def mirrored(p):
        v = to_layer(p)
        return to_world((2 * MIRROR_I - v[0], v[1], v[2]))

    def segments(stroke, mirror):
        tips = [mirrored(t) for t in stroke["tips"]] if mirror else stroke["tips"]
        return [(tips[i], tips[i + 1]) for i in range(len(tips) - 1)] + [(tips[0], tips[0])]

    kept = [(a, b, s["radius"]) for s in strokes if not s["undone"] for m in (False, True) for a, b in segments(s, m)]
    if not kept:
        sys.exit("e2e_paint_check: every stroke was undone; nothing is left to check")
    # 1.8 voxels for the tip's rasterisation, plus 5 mm of tracking slack in the room, which is
    # 5 mm / scale in the world while the world is shown at `scale` (the smallest it was).
    tolerance = voxel * 1.8 + 0.005 / min(n[1] for n in navs)
    painted, far, near = 0, [], {False: 0, True: 0}
    with open(voxels_path) as f:
        header = f.readline().strip()
        if header != "layer,i,j,k,r,g,b,a":
            sys.exit(f"e2e_paint_check: {voxels_path} does not start with the documented header: {header!r}")
        for line in f:
            layer, i, j, k, r, g, b, a = (int(x) for x in line.split(","))
            local = (i + 0.5, j + 0.5, k + 0.5)
            if math.dist(local, BALL_CENTRE_VOXELS) <= BALL_RADIUS_VOXELS + 1.0:
                continue  # the scene's ball
            centre = to_world(local)
            painted += 1
            near[local[0] < MIRROR_I] += 1
            d = min(distance_to_segment(centre, a_, b_) - radius for a_, b_, radius in kept)
            if d > tolerance:
                far.append((centre, d))
    print(f"e2e_paint_check: {len(strokes)} strokes ({undone} undone), {sum(len(s['tips']) for s in strokes)} painting "
          f"frames, {painted} painted voxels ({near[False]} on the painted side of the mirror, {near[True]} on the "
          f"mirrored side); the world at scale {navs[-1][1]:.3f} at the end")
    if min(near.values()) < 50:
        sys.exit(f"e2e_paint_check: {near[False]} and {near[True]} voxels were painted along the path and its mirror "
                 "image: want at least 50 on each side")
    if far:
        centre, d = max(far, key=lambda x: x[1])
        sys.exit(f"e2e_paint_check: {len(far)} painted voxels lie off the kept strokes and their mirror images, "
                 f"the worst at {centre} ({d:.3f} m beyond the tip); undone strokes must leave nothing")


if __name__ == "__main__":
    args = sys.argv[1:]
    expect_undo = "--expect-undo" in args
    args = [a for a in args if a != "--expect-undo"]
    if len(args) != 3:
        sys.exit(__doc__)
    main(args[0], args[1], args[2], expect_undo)
