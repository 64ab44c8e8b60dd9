#!/usr/bin/python3
"""The desktop brush lands where the cursor points (ctest desktop_tools): in one polyvox run, a
paint drag (paint's number key, its place in the tool buttons line) across the ball's middle and,
after a click on the toolbar's `remove` button, a remove drag along a lower row. From the camera
line polyvox prints we cast our own rays through the cursor path onto the analytic ball; the
voxels written on SIGTERM must be recoloured only near the first path (on the surface, in the
brush colour) and missing only near the second, ends included.
Usage: desktop_tools_test.py POLYVOX REFERENCE_CSV WORK_DIR"""
import math
import os
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import desktop_run  # noqa: E402
import scene_geometry as geo  # noqa: E402
import x_session  # noqa: E402

NAME = "desktop_tools"
TOOLS = ("add", "paint", "remove", "smooth")  # tools that must be on the bar (there may be more)


def check(condition, message):
    if not condition:
        raise x_session.TestFailure(message)


def tool_buttons(run):
    buttons = desktop_run.tool_buttons(run.app)
    line = ", ".join(f"{t} {x:.0f} {y:.0f}" for t, (x, y) in buttons.items())
    check(all(t in buttons for t in TOOLS),
          f"the tool buttons line names {sorted(buttons)}, without all of {list(TOOLS)}: {line}")
    check(list(buttons) == sorted(buttons), f"the tool buttons line is not in sorted file order: {line}")
    ys = [y for _, y in buttons.values()]
    check(ys == sorted(ys) and len(set(ys)) == len(ys), f"the tool buttons are not top to bottom in file order: {line}")
    check(all(x < 200 for x, _ in buttons.values()), f"the tool buttons are not at the window's left edge: {line}")
    print(f"{NAME}: tool buttons, top to bottom: " + ", ".join(f"{t} at {buttons[t]}" for t in buttons))
    return buttons


def check_path_ends(what, keys, placement, hits, tolerance):
    """Both ends of the predicted path have one of keys (voxels) within tolerance."""
    points = [placement.centre(*k[1:]) for k in keys]
    for end, hit in (("first", hits[0]), ("last", hits[-1])):
        nearest = min(math.dist(p, hit) for p in points)
        check(nearest <= tolerance, f"no {what} voxel near the path's {end} point {desktop_run.fmt(hit)}: the nearest "
                                    f"is {nearest * 1000:.1f} mm away (tolerance {tolerance * 1000:.0f} mm)")
        print(f"{NAME}: {what} voxel {nearest * 1000:.1f} mm from the path's {end} point {desktop_run.fmt(hit)}")


def on_blend(c, old, new, tolerance=2):
    """c is old blended towards new by some weight in 0..1 (channel by channel, as paint blends)."""
    a = max(range(4), key=lambda n: abs(new[n] - old[n]))
    w = (c[a] - old[a]) / (new[a] - old[a])
    return -0.01 <= w <= 1.01 and all(abs(old[n] + (new[n] - old[n]) * w - c[n]) <= tolerance for n in range(4))


def check_paint(ref, voxels, recoloured, placement, ball, hits, ball_colour):
    tol = ball.tolerance
    check(recoloured, "the paint drag recoloured no voxel")
    brush = [k for k in recoloured if geo.close_colour(voxels[k], desktop_run.BRUSH_COLOUR, 1)]
    check(brush, f"{len(recoloured)} voxels were recoloured but none has the brush colour {desktop_run.BRUSH_COLOUR}; "
                 f"e.g. {voxels[recoloured[0]]}")
    off_blend = [k for k in recoloured if not on_blend(voxels[k], ball_colour, desktop_run.BRUSH_COLOUR)]
    if off_blend:
        raise x_session.TestFailure(f"{len(off_blend)} recoloured voxels are not the ball's {ball_colour} blended "
                                    f"towards the brush's {desktop_run.BRUSH_COLOUR}, e.g. {voxels[off_blend[0]]}")
    points = {k: placement.centre(*k[1:]) for k in recoloured}
    deepest = max(abs(ball.depth(p)) for p in points.values())
    check(deepest <= tol, f"a recoloured voxel is {deepest * 1000:.1f} mm from the ball's surface "
                          f"(at most the brush radius and 2 voxels, {tol * 1000:.0f} mm)")
    path = geo.Path(hits)
    distances = {k: path.distance(p) for k, p in points.items()}
    farthest_key = max(distances, key=distances.get)
    farthest = distances[farthest_key]
    check(farthest <= tol, f"recoloured voxel {farthest_key[1:]} at {desktop_run.fmt(points[farthest_key])} is "
                           f"{farthest * 1000:.1f} mm from the cursor's path on the ball "
                           f"(tolerance {tol * 1000:.0f} mm)")
    near = desktop_run.near_path_count(ref, placement, hits, tol)
    print(f"{NAME}: paint: {len(recoloured)} voxels recoloured, {len(brush)} of them the brush colour "
          f"{desktop_run.BRUSH_COLOUR}, the rest on the blend from {ball_colour}; all within "
          f"{deepest * 1000:.1f} mm of the surface and {farthest * 1000:.1f} mm of the predicted path "
          f"(tolerance {tol * 1000:.0f} mm); the {len(ref) - near} voxels farther from it keep the ball's colour")
    check_path_ends("recoloured", recoloured, placement, hits, tol)


def check_remove(removed, added, placement, ball, hits):
    tol = ball.tolerance
    if added:
        raise x_session.TestFailure(f"{len(added)} voxels appeared that the ball alone does not have, e.g. {added[0]}")
    check(removed, "the remove drag removed no voxel")
    points = {k: placement.centre(*k[1:]) for k in removed}
    path = geo.Path(hits)
    distances = {k: path.distance(p) for k, p in points.items()}
    farthest_key = max(distances, key=distances.get)
    farthest = distances[farthest_key]
    check(farthest <= tol, f"missing voxel {farthest_key[1:]} at {desktop_run.fmt(points[farthest_key])} is "
                           f"{farthest * 1000:.1f} mm from the remove path on the ball (tolerance {tol * 1000:.0f} mm)")
    deepest = max(ball.depth(p) for p in points.values())
    print(f"{NAME}: remove: {len(removed)} voxels missing, all within {farthest * 1000:.1f} mm of the predicted "
          f"path (tolerance {tol * 1000:.0f} mm), the deepest {deepest * 1000:.1f} mm below the surface; none added")
    check_path_ends("missing", removed, placement, hits, tol)


def main(polyvox, reference_csv, work):
    x_session.require_tools()
    ref = desktop_run.read_reference(reference_csv)
    ball = desktop_run.Ball(desktop_run.SCRIPT_PLACEMENT)  # run.stop() checks the run placed it there
    ball_colour = desktop_run.check_reference(NAME, ref, ball)
    run = desktop_run.Run(NAME, polyvox, work)
    try:
        buttons = tool_buttons(run)
        (cx, cy), half_w, half_h = run.ball_on_screen(ball)
        print(f"{NAME}: the ball is centred at window pixel ({cx:.0f}, {cy:.0f}), {2 * half_w} x {2 * half_h} px")
        paint_pixels, paint_hits = run.plan_path(ball, round(cy))
        # A row below the middle (above it where the ball reaches past the safe area's bottom).
        below = cy + 0.55 * half_h
        remove_row = below if below <= desktop_run.SAFE_Y[1] else cy - 0.55 * half_h
        remove_pixels, remove_hits = run.plan_path(ball, round(remove_row))
        gap = min(geo.distance_to_path(p, paint_hits) for p in remove_hits)
        check(gap > 2 * ball.tolerance + 4 * ball.voxel,
              f"the planned paths are {gap * 1000:.0f} mm apart on the ball, too close to tell their voxels apart")

        run.x.move(run.wid, *paint_pixels[0], pause=0.3)
        paint_key = desktop_run.tool_key(buttons, "paint")
        run.x.key(paint_key, pause=1.5)
        run.drag(paint_pixels)
        print(f"{NAME}: paint (key {paint_key}): dragged from {paint_pixels[0]} to {paint_pixels[-1]}, on the ball "
              f"{desktop_run.fmt(paint_hits[0])} to {desktop_run.fmt(paint_hits[-1])}")

        run.x.move(run.wid, *buttons["remove"], pause=0.3)
        run.x.click(1, pause=1.5)
        run.drag(remove_pixels)
        print(f"{NAME}: remove (its button): dragged from {remove_pixels[0]} to {remove_pixels[-1]}, on the ball "
              f"{desktop_run.fmt(remove_hits[0])} to {desktop_run.fmt(remove_hits[-1])} ({gap * 1000:.0f} mm "
              f"from the paint path)")
        time.sleep(1)

        voxels, placement = run.stop()
        recoloured, removed, added = desktop_run.compare(ref, voxels)
        check_paint(ref, voxels, recoloured, placement, ball, paint_hits, ball_colour)
        check_remove(removed, added, placement, ball, remove_hits)
        check(len(voxels) < len(ref),
              f"{len(voxels)} voxels after the remove drag, not fewer than the ball's {len(ref)}")
        print(f"{NAME}: {len(voxels)} voxels after both drags, {len(ref)} in the ball alone")
    finally:
        run.close()
    print(f"{NAME}: PASS")


if __name__ == "__main__":
    x_session.run_main(NAME, main, 3, __doc__)
