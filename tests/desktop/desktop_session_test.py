#!/usr/bin/python3
"""The desktop painting mode as a user sees it, in one polyvox run (ctest desktop_session): the
window's status bar (its colour along the bottom, light text) and no error box; a paint drag
(paint's number key) shows orange in the view, Ctrl+Z takes it away and the voxels written on
SIGTERM equal the ball alone; Ctrl+S writes DOCUMENTS/painting.pvox with the scene file magic; wheel-up at the window's
centre makes the ball's blue cover more of the view. One run because each start costs seconds and kernels.
Usage: desktop_session_test.py POLYVOX REFERENCE_CSV WORK_DIR"""
import os
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import desktop_run  # noqa: E402
import window_pixels as px  # noqa: E402
import x_session  # noqa: E402

NAME = "desktop_session"
SCENE_MAGIC = b"PVOX\r\n\x1a\n"  # docs/scene-format.md
WHEEL_CLICKS = 3


def check(condition, message):
    if not condition:
        raise x_session.TestFailure(message)


def check_window_chrome(shot, when):
    rows, width_share, light = px.status_bar(shot)
    check(len(rows) >= 12, f"{when}: {len(rows)} of the bottom 40 rows are mostly the status bar's {px.STATUS_BAR} "
                           f"(a bar of ~22-26 px is expected)")
    check(width_share >= 0.9, f"{when}: the status bar's colour covers {width_share:.0%} of the width")
    check(light >= 20, f"{when}: {light} light pixels (text) on the status bar")
    errors = px.count_colour(shot, px.ERROR_BOX)
    check(errors == 0, f"{when}: {errors} pixels of the error box colour {px.ERROR_BOX}")
    print(f"{NAME}: {when}: status bar in rows {min(rows)}..{max(rows)} ({len(rows)} rows), its colour across "
          f"{width_share:.0%} of the width, {light} light text pixels; no pixel of the error colour")


def shot_until(run, path, measure, ok, timeout=30.0):
    """Screenshots every half second until ok(measure(shot)) or the timeout: the window draws the
    change a frame or more after the input, later on a loaded machine. Returns the last (shot, value)."""
    deadline = time.monotonic() + timeout
    while True:
        shot = run.x.screenshot(run.wid, path)
        value = measure(shot)
        if ok(value) or time.monotonic() > deadline:
            return shot, value
        time.sleep(0.5)


def main(polyvox, reference_csv, work):
    x_session.require_tools()
    ref = desktop_run.read_reference(reference_csv)
    ball = desktop_run.Ball(desktop_run.SCRIPT_PLACEMENT)  # run.stop() checks the run placed it there
    desktop_run.check_reference(NAME, ref, ball)
    shots = lambda name: os.path.join(work, name + ".xwd")  # noqa: E731
    run = desktop_run.Run(NAME, polyvox, work)
    try:

        # 6. The window at rest: status bar, no error.
        run.park_pointer(ball)
        time.sleep(1.5)
        start = run.x.screenshot(run.wid, shots("start"))
        check((start.width, start.height) == desktop_run.WINDOW_SIZE, f"the screenshot is {start.width}x{start.height}")
        check_window_chrome(start, "at start")

        # 1 (seen) and 3. A paint drag shows the brush's colour; Ctrl+Z takes it back.
        (cx, cy), half_w, half_h = run.ball_on_screen(ball)
        print(f"{NAME}: the ball is centred at window pixel ({cx:.0f}, {cy:.0f}), {2 * half_w} x {2 * half_h} px")
        pixels, hits = run.plan_path(ball, round(cy))
        band = (pixels[0][0] - 10, cy - 25, pixels[-1][0] + 10, cy + 25)
        before = px.count_brush_hue(start, band)
        paint_key = desktop_run.tool_key(desktop_run.tool_buttons(run.app), "paint")
        run.x.key(paint_key, pause=1.5)
        run.drag(pixels)
        print(f"{NAME}: dragged with the paint tool (key {paint_key}) from {pixels[0]} to {pixels[-1]} "
              f"(on the ball: {desktop_run.fmt(hits[0])} to {desktop_run.fmt(hits[-1])})")
        run.park_pointer(ball)
        painted_shot, painted = shot_until(run, shots("painted"), lambda s: px.count_brush_hue(s, band),
                                           lambda n: n >= 100 and n > 5 * (before + 1))
        check(painted >= 100 and painted > 5 * (before + 1),
              f"the drag left {painted} orange pixels along its path (before it: {before}); nothing was painted")
        run.x.key("ctrl+z", pause=0.5)
        undone_shot, undone = shot_until(run, shots("undone"), lambda s: px.count_brush_hue(s, band),
                                         lambda n: n <= before + max(10, painted // 20))
        check(undone <= before + max(10, painted // 20),
              f"after Ctrl+Z {undone} orange pixels remain along the path (before the drag: {before}, "
              f"after: {painted})")
        check_window_chrome(undone_shot, "after the drag and Ctrl+Z")
        print(f"{NAME}: orange pixels along the path: {before} before the drag, {painted} after, {undone} after Ctrl+Z")

        # 4. Ctrl+S saves the painting in the documents folder.
        saved = os.path.join(run.documents, "painting.pvox")
        run.x.key("ctrl+s", pause=0.5)
        deadline = time.monotonic() + 30
        written = lambda: os.path.exists(saved) and os.path.getsize(saved) >= len(SCENE_MAGIC)  # noqa: E731
        while time.monotonic() < deadline and not written():
            time.sleep(0.25)
        check(os.path.exists(saved), f"Ctrl+S wrote no {saved} within 30 s")
        with open(saved, "rb") as f:
            head = f.read(len(SCENE_MAGIC))
        check(head == SCENE_MAGIC, f"{saved} starts with {head!r}, not the scene file magic {SCENE_MAGIC!r}")
        print(f"{NAME}: Ctrl+S wrote {saved}: {os.path.getsize(saved)} bytes, starting with the scene file magic")

        # 2. Wheel up at the window's centre: the ball covers more of the view.
        centre = (desktop_run.WINDOW_SIZE[0] // 2, desktop_run.WINDOW_SIZE[1] // 2)
        run.x.move(run.wid, *centre, pause=1.5)
        near_shot = run.x.screenshot(run.wid, shots("before-wheel"))
        before_px = px.count_ball_hue(near_shot)
        for _ in range(WHEEL_CLICKS):
            run.x.click(4, pause=0.4)
        zoomed_shot, after_px = shot_until(run, shots("after-wheel"), px.count_ball_hue, lambda n: n > 1.1 * before_px)
        check(before_px >= 1000, f"only {before_px} pixels of the view have the ball's blue before the wheel")
        check(after_px > 1.1 * before_px,
              f"after {WHEEL_CLICKS} wheel-up clicks the ball's blue covers {after_px} pixels of the view, before "
              f"them {before_px}: the ball did not grow")
        print(f"{NAME}: wheel up x{WHEEL_CLICKS} at {centre}: pixels of the view in the ball's blue "
              f"{before_px} -> {after_px} ({after_px / before_px:.2f}x)")

        # 3. What SIGTERM wrote is the ball alone: the drag was undone.
        voxels, _ = run.stop()
        recoloured, removed, added = desktop_run.compare(ref, voxels)
        brush = sum(1 for c in voxels.values() if all(abs(a - b) <= 1 for a, b in zip(c, desktop_run.BRUSH_COLOUR)))
        check(not (recoloured or removed or added) and brush == 0,
              f"after Ctrl+Z the voxels differ from the ball alone: {len(voxels)} voxels (the ball: {len(ref)}), "
              f"{len(recoloured)} recoloured, {len(removed)} missing, {len(added)} added, {brush} of the brush colour")
        print(f"{NAME}: the voxels after Ctrl+Z equal the ball alone: {len(voxels)} voxels, none of the brush colour "
              f"{desktop_run.BRUSH_COLOUR}")
    finally:
        run.close()
    print(f"{NAME}: PASS")


if __name__ == "__main__":
    x_session.run_main(NAME, main, 3, __doc__)
