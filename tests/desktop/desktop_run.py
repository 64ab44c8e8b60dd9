"""One `polyvox --desktop` run of the desktop tests' scene (sphere_scene.json: a blue ball of radius
0.2 m, 40 voxels of 5 mm, centred on voxel corner (64, 64, 64) of layer 0) on its own Xvfb: start,
wait for the first frame and the camera line, find the window, plan cursor paths across the ball
with our own pinhole maths, stop with SIGTERM and read --voxels. What the tests compare the
painting with is the ball alone, written by `polyvox replay` (the ctest fixture desktop_reference)."""
import math
import os
import re
import shutil
import time

import scene_geometry as geo
import x_session

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "sphere_scene.json")
# Layer 0 as sphere_scene.json makes it: cursor paths are planned with it before the run has
# written anything, and the placement the run writes must be this one.
SCRIPT_PLACEMENT = geo.LayerPlacement((-0.32, 0.68, -0.32), (1.0, 0.0, 0.0, 0.0), 0.005)
BALL_CENTRE_VOXELS = (64.0, 64.0, 64.0)  # a voxel corner, in layer 0's grid
BALL_RADIUS_VOXELS = 40.0
BRUSH_COLOUR = geo.colour_bytes((0.90, 0.55, 0.20, 1.0))  # the desktop's default brush, as the CSV writes it
BRUSH_RADIUS = 0.025  # half the default 5 cm extent
WINDOW_SIZE = (1280, 720)
# Keep the cursor where no side panel, menu or status bar is (the contract of the desktop layout).
SAFE_X, SAFE_Y = (400, 880), (200, 520)
FIRST_FRAME = r"^polyvox: first frame after ([0-9.]+) s"
START_TIMEOUT_S = 180  # the first start on a cold PoCL cache builds every kernel
# Printed once the first frame has listed the tools: "add X Y, paint X Y, ..." in key order (1, 2, ...).
TOOL_BUTTONS_LINE = r"^polyvox: tool buttons: (.*)$"


class Ball:
    """The test scene's ball in the world, placed by layer 0's transform."""

    def __init__(self, placement):
        s = placement.voxel_size
        self.placement = placement
        self.centre = geo.add(placement.position, geo.rotate(placement.orientation, geo.scale(BALL_CENTRE_VOXELS, s)))
        self.radius = BALL_RADIUS_VOXELS * s
        self.voxel = s
        # How far a voxel the brush touched may be from the tip's path: the brush radius, and two
        # voxels for the staircase surface the app sees instead of the analytic ball.
        self.tolerance = BRUSH_RADIUS + 2 * s

    def depth(self, p):
        """How far p is inside the ball's surface (negative: outside)."""
        return self.radius - math.dist(p, self.centre)


class Run:
    def __init__(self, name, polyvox, work):
        self.name = name
        self.work = work
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(work)
        self.documents = os.path.join(work, "documents")
        self.voxels_path = os.path.join(work, "voxels.csv")
        self.input_log = os.path.join(work, "input.jsonl")
        self.x = x_session.XServer(os.path.join(work, "xvfb.log"))
        self.app = None
        try:
            print(f"{name}: Xvfb on display {self.x.display}; polyvox's log: {os.path.join(work, 'polyvox.log')}")
            self.app = x_session.App(polyvox, ["--desktop", "--scene", SCRIPT, "--documents", self.documents,
                                               "--autosave", "0", "--voxels", self.voxels_path,
                                               "--input-log", self.input_log],
                                     self.x, os.path.join(work, "polyvox.log"), os.path.join(work, "config"))
            first = self.app.wait_for(FIRST_FRAME, START_TIMEOUT_S, what="\"polyvox: first frame after N s\"")
            print(f"{name}: polyvox says its first frame came after {first.group(1)} s")
            self.camera = self.wait_for_camera()
            # The main window: named PolyVox..., and of the contract's size where several match.
            windows = {w: self.x.window_geometry(w) for w in self.x.find_windows("^PolyVox")}
            self.wid = next((w for w, g in windows.items() if g[2:] == WINDOW_SIZE), next(iter(windows)))
            title = self.x.xdotool("getwindowname", self.wid).strip()
            geometry = windows[self.wid]
            print(f"{name}: window {self.wid} \"{title}\" at {geometry[:2]}, {geometry[2]}x{geometry[3]}")
            if geometry[2:] != WINDOW_SIZE:
                raise x_session.TestFailure(f"the window is {geometry[2]}x{geometry[3]}, not "
                                            f"{WINDOW_SIZE[0]}x{WINDOW_SIZE[1]}")
            # The view is centred in the window; where it is the whole window the offset is 0.
            self.offset = ((WINDOW_SIZE[0] - self.camera.width) / 2, (WINDOW_SIZE[1] - self.camera.height) / 2)
            print(f"{name}: camera {self.camera}; view offset in the window {self.offset}")
            time.sleep(3)  # the tools' kernels finish building in the background after the first frame
        except BaseException:
            self.close()
            raise

    def wait_for_camera(self, after=0, timeout=60):
        what = "camera line (polyvox: camera eye X Y Z target X Y Z up X Y Z fov_y DEG viewport W H)"
        m = self.app.wait_for(geo.CAMERA_LINE.pattern, timeout, after, what=what)
        return geo.Camera.parse(m.group(0))

    def close(self):
        if self.app:
            self.app.kill()
        self.x.stop()

    def stop(self):
        """SIGTERM; the voxels it wrote and layer 0's placement (from the CSV's header, else the log)."""
        self.settle()  # what was sent has been handled
        status = self.app.terminate()
        if status != 143:
            raise x_session.TestFailure(f"polyvox exited with status {status} after SIGTERM, not 143; its last lines:\n"
                                        + self.app.tail())
        if not os.path.exists(self.voxels_path):
            raise x_session.TestFailure(f"polyvox stopped by SIGTERM wrote no {self.voxels_path}")
        voxels, header = geo.read_voxels(self.voxels_path)
        placements, source = geo.layer_placements(header), "the CSV's header"
        if 0 not in placements:
            placements, source = geo.layer_placements(self.app.lines), "polyvox's log"
        if 0 not in placements:
            raise x_session.TestFailure(f"neither {self.voxels_path}'s header nor polyvox's log says where layer 0 is")
        p, q = placements[0], SCRIPT_PLACEMENT
        if (max(abs(a - b) for a, b in zip(p.position + p.orientation, q.position + q.orientation)) > 1e-4
                or abs(p.voxel_size - q.voxel_size) > 1e-7):
            raise x_session.TestFailure(f"layer 0 is at {p} ({source}), not where the script put it ({q}), so the "
                                        "cursor paths were planned against a ball that is not there")
        print(f"{self.name}: polyvox stopped (status 143); {len(voxels)} voxels; layer 0 ({source}): {p}")
        return voxels, p

    def ray(self, wx, wy):
        """The world ray (eye, direction) under window pixel (wx, wy)."""
        return self.camera.eye, self.camera.ray(wx - self.offset[0], wy - self.offset[1])

    def hit(self, ball, wx, wy):
        eye, d = self.ray(wx, wy)
        return geo.first_hit(eye, d, ball.centre, ball.radius)

    def ball_on_screen(self, ball):
        """The window pixel of the ball's centre, and its half width and height there in pixels."""
        p = self.camera.project(ball.centre)
        if p is None:
            raise x_session.TestFailure("the ball is behind the camera")
        cx, cy = p[0] + self.offset[0], p[1] + self.offset[1]
        return (cx, cy), self.half_extent(ball, cx, cy, 1, 0), self.half_extent(ball, cx, cy, 0, 1)

    def half_extent(self, ball, cx, cy, dx, dy):
        n = 0
        while self.hit(ball, cx + (n + 1) * dx, cy + (n + 1) * dy) is not None and n < 4000:
            n += 1
        return n

    def plan_path(self, ball, row, share=0.75, steps=40):
        """A horizontal drag along window row `row` over share of the ball's width there (within the
        safe area): its window pixels and, for each, where the cursor's ray first meets the ball."""
        (cx, _), _, _ = self.ball_on_screen(ball)
        half = self.half_extent(ball, cx, row, 1, 0)
        x0, x1 = max(SAFE_X[0], cx - share * half), min(SAFE_X[1], cx + share * half)
        if not SAFE_Y[0] <= row <= SAFE_Y[1] or x1 - x0 < 40:
            raise x_session.TestFailure(f"the ball is not where a drag can reach it: row {row:.0f}, "
                                        f"x {x0:.0f}..{x1:.0f} "
                                        f"(the safe area is x {SAFE_X}, y {SAFE_Y}); camera {self.camera}")
        pixels = [(x0 + (x1 - x0) * n / steps, row) for n in range(steps + 1)]
        hits = [self.hit(ball, *p) for p in pixels]
        if any(h is None for h in hits):
            raise x_session.TestFailure(f"the planned path along row {row:.0f} leaves the ball")
        return pixels, hits

    def frames_logged(self):
        try:
            with open(self.input_log, "rb") as f:
                return f.read().count(b"\n")
        except FileNotFoundError:
            return 0

    def settle(self, frames=3, timeout=60):
        """Waits until polyvox has begun `frames` more frames (one input-log line each; idle, it
        still ticks four times a second): every event sent before this call has then been handled,
        however loaded the machine."""
        start, deadline = self.frames_logged(), time.monotonic() + timeout
        while self.frames_logged() < start + frames:
            if time.monotonic() > deadline:
                raise x_session.TestFailure(f"polyvox ran fewer than {frames} frames in {timeout} s")
            time.sleep(0.1)

    def drag(self, pixels):
        steps = len(pixels) - 1
        self.x.drag(self.wid, pixels[0], pixels[-1], steps=steps)
        self.settle()  # the stroke's last segments reach the voxels

    def park_pointer(self, ball):
        """Moves the pointer to a corner of the safe area off the ball (no brush preview on it)."""
        for spot in ((SAFE_X[0] + 10, SAFE_Y[0] + 10), (SAFE_X[1] - 10, SAFE_Y[0] + 10),
                     (SAFE_X[0] + 10, SAFE_Y[1] - 10), (SAFE_X[1] - 10, SAFE_Y[1] - 10)):
            if self.hit(ball, *spot) is None:
                self.x.move(self.wid, *spot, pause=0.2)
                return spot
        raise x_session.TestFailure("every corner of the safe area is on the ball; the framing is too close")


def read_reference(path):
    if not os.path.exists(path):
        raise x_session.TestFailure(f"no reference voxels {path} (the ctest fixture desktop_reference writes them)")
    voxels, _ = geo.read_voxels(path)
    if not voxels:
        raise x_session.TestFailure(f"{path} holds no voxels")
    return voxels


def check_reference(name, ref, ball):
    """The ball alone is the ball the test's maths assume: its count and centre."""
    layer0 = [k for k in ref if k[0] == 0]
    expected = 4.0 / 3.0 * math.pi * BALL_RADIUS_VOXELS ** 3
    mean = [sum(k[a + 1] + 0.5 for k in layer0) / len(layer0) for a in range(3)]
    off = math.dist(mean, BALL_CENTRE_VOXELS)
    if abs(len(layer0) - expected) > 0.03 * expected or off > 1.0:
        raise x_session.TestFailure(f"the reference ball has {len(layer0)} voxels (expected about {expected:.0f}) "
                                    f"centred {off:.2f} voxels from {BALL_CENTRE_VOXELS}")
    colours = {}
    for c in ref.values():
        colours[c] = colours.get(c, 0) + 1
    colour = max(colours, key=colours.get)
    print(f"{name}: the ball alone: {len(layer0)} voxels (a ball of {BALL_RADIUS_VOXELS:g} voxels: {expected:.0f}), "
          f"centred {off:.2f} voxels from {BALL_CENTRE_VOXELS}, colour {colour}")
    return colour


def compare(ref, voxels):
    """(recoloured keys, removed keys, added keys) of voxels against the ball alone."""
    recoloured = [k for k, c in voxels.items() if k in ref and ref[k] != c]
    removed = [k for k in ref if k not in voxels]
    added = [k for k in voxels if k not in ref]
    return recoloured, removed, added


def near_path_count(ref, placement, path, tolerance):
    """How many of the reference voxels lie within tolerance of the path (the rest are far)."""
    lo = [min(p[a] for p in path) - tolerance for a in range(3)]
    hi = [max(p[a] for p in path) + tolerance for a in range(3)]
    # The world box around the path as a box of grid indices, so only voxels in it are measured.
    corners = [placement.grid_coordinates((x, y, z)) for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
               for z in (lo[2], hi[2])]
    first = [math.floor(min(c[a] for c in corners)) - 1 for a in range(3)]
    last = [math.ceil(max(c[a] for c in corners)) + 1 for a in range(3)]
    measured = geo.Path(path)
    count = 0
    for key in ref:
        if all(first[a] <= key[a + 1] <= last[a] for a in range(3)):
            if measured.distance(placement.centre(*key[1:])) <= tolerance:
                count += 1
    return count


def fmt(p):
    return "(" + ", ".join(f"{c:.3f}" for c in p) + ")"


def tool_buttons(app, timeout=60):
    """The tool buttons polyvox printed, {name: (x, y)} in the line's order, which is the key order."""
    line = app.wait_for(TOOL_BUTTONS_LINE, timeout, what="\"polyvox: tool buttons: add X Y, paint X Y, ...\"").group(1)
    return {m.group(1): (float(m.group(2)), float(m.group(3)))
            for m in re.finditer(r"([A-Za-z0-9_-]+)\s+(-?[0-9.]+)\s+(-?[0-9.]+)", line)}


def tool_key(buttons, tool):
    """The number key (xdotool name) that picks `tool`: its 1-based place on the Tools bar, which the
    set of kernels/tools decides, so it is read from polyvox's line rather than assumed."""
    names = list(buttons)
    if tool not in names:
        raise x_session.TestFailure(f"polyvox's tool buttons are {names}, without {tool!r}")
    number = names.index(tool) + 1
    if number > 9:
        raise x_session.TestFailure(f"{tool!r} is tool {number} of {names}: no number key picks it")
    return str(number)
