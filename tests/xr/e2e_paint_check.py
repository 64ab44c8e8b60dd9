#!/usr/bin/python3
"""The painting half of the XR end-to-end test (issue 8): the voxels polyvox wrote on exit
(--voxels) lie along the path the scripted right controller's brush tip took while its trigger
was held, as polyvox's own input log recorded it, within the brush radius and a voxel.

Usage: e2e_paint_check.py INPUT_LOG VOXELS_CSV APP_LOG
The scene is assets/strokes/sphere.json: one layer of 1 cm voxels holding a ball of radius 0.45 m at
the layer's centre (voxel 64, 64, 64); the script's left hand grabs and moves the layer before the
right hand paints, so the layer's final transform comes from the app's log ("polyvox: layer 0
position ... orientation w x y z voxel_size ..."). Painted voxels are the ones outside the ball."""
import json
import math
import sys

BALL_CENTRE_VOXELS, BALL_RADIUS_VOXELS = (64.0, 64.0, 64.0), 45.0
TIP_OFFSET = 0.06       # the tip, ahead of the aim pose (ControlSettings::tip_offset)
BRUSH_RADIUS = 0.025    # half the default brush extent (ui::Brush)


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


def layer_transform(app_log):
    for line in open(app_log):
        if line.startswith("polyvox: layer 0 position"):
            f = line.split()
            position = tuple(float(x) for x in f[4:7])
            w, x, y, z = (float(v) for v in f[8:12])
            return position, (x, y, z, w), float(f[13])
    sys.exit(f"e2e_paint_check: {app_log} does not say where layer 0 is")


def main(log_path, voxels_path, app_log):
    corner, orientation, voxel = layer_transform(app_log)
    tolerance = voxel * 1.8 + 0.005
    strokes, current = [], []
    for line in open(log_path):
        frame = json.loads(line)
        right = frame["right"]
        painting = frame.get("focused") and right.get("aim_valid") and right["stroke"] in ("begin", "continue", "resume")
        if painting:
            tip = [right["aim"]["p"][i] + d for i, d in enumerate(rotate(right["aim"]["q"], (0.0, 0.0, -TIP_OFFSET)))]
            current.append(tip)
        elif current:
            strokes.append(current)
            current = []
    if current:
        strokes.append(current)
    if not strokes:
        sys.exit("e2e_paint_check: the input log has no frame where the right hand was painting")
    segments = [(s[i], s[i + 1]) for s in strokes for i in range(len(s) - 1)] + [(s[0], s[0]) for s in strokes]

    painted, far = 0, []
    with open(voxels_path) as f:
        header = f.readline().strip()
        if header != "layer,i,j,k,r,g,b,a":
            sys.exit(f"e2e_paint_check: {voxels_path} does not start with the documented header: {header!r}")
        for line in f:
            layer, i, j, k, r, g, b, a = (int(x) for x in line.split(","))
            local = (i + 0.5, j + 0.5, k + 0.5)
            if math.dist(local, BALL_CENTRE_VOXELS) <= BALL_RADIUS_VOXELS + 1.0:
                continue  # the scene's ball
            turned = rotate(orientation, tuple(voxel * c for c in local))
            centre = [corner[n] + turned[n] for n in range(3)]
            painted += 1
            d = min(distance_to_segment(centre, a_, b_) for a_, b_ in segments)
            if d > BRUSH_RADIUS + tolerance:
                far.append((centre, d))
    print(f"e2e_paint_check: {len(strokes)} strokes, {sum(map(len, strokes))} painting frames, {painted} painted voxels")
    if painted < 50:
        sys.exit(f"e2e_paint_check: only {painted} voxels were painted along the path")
    if far:
        centre, d = max(far, key=lambda x: x[1])
        sys.exit(f"e2e_paint_check: {len(far)} painted voxels lie off the path, the worst at {centre} ({d:.3f} m)")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], sys.argv[3])
