#!/usr/bin/python3
"""The desktop tests' plumbing, without polyvox (ctest desktop_harness, label desktop): a private
Xvfb starts and names its display, xdotool finds a window by name (xlogo, from x11-apps like xwd)
and moves the pointer to window-relative pixels, and our XWD reader decodes xwd's screenshots with
the right size and channel order (a red window with a blue logo), the same pixels in a shot of the
window and of the root. When this fails, the polyvox desktop tests' failures say nothing about polyvox.
Usage: harness_selftest.py WORK_DIR"""
import os
import shutil
import subprocess
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import x_session  # noqa: E402

NAME = "desktop_harness"
WIN_X, WIN_Y, WIN_W, WIN_H = 50, 60, 200, 100
RED, BLUE = (255, 0, 0), (0, 0, 255)


def check(condition, message):
    if not condition:
        raise x_session.TestFailure(message)


def main(work):
    x_session.require_tools()
    if not shutil.which("xlogo"):
        raise x_session.TestFailure("missing xlogo (Debian package x11-apps)")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    x = x_session.XServer(os.path.join(work, "xvfb.log"))
    logo = None
    try:
        print(f"{NAME}: Xvfb is on display {x.display}")
        logo = subprocess.Popen(["xlogo", "-bw", "0", "-geometry", f"{WIN_W}x{WIN_H}+{WIN_X}+{WIN_Y}",
                                 "-bg", "red", "-fg", "blue"],
                                env=x.env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        wid = x.find_window("^xlogo$", timeout=30)
        time.sleep(0.5)  # xlogo draws after it is mapped
        geometry = x.window_geometry(wid)
        check(geometry == (WIN_X, WIN_Y, WIN_W, WIN_H),
              f"xlogo's window is at {geometry}, not where it was asked to be")
        print(f"{NAME}: xdotool found window {wid} at {geometry}")

        x.move(wid, 30, 40)
        check(x.pointer() == (WIN_X + 30, WIN_Y + 40),
              f"mousemove --window to (30, 40) put the pointer at {x.pointer()}")
        print(f"{NAME}: mousemove --window {wid} 30 40 put the pointer at {x.pointer()} on the screen")

        shot = x.screenshot(wid, os.path.join(work, "xlogo.xwd"))
        check((shot.width, shot.height) == (WIN_W, WIN_H), f"the window's screenshot is {shot.width}x{shot.height}")
        counts = {}
        for _, _, p in shot.pixels():
            counts[p] = counts.get(p, 0) + 1
        red, blue = counts.get(RED, 0), counts.get(BLUE, 0)
        commonest = sorted(counts.items(), key=lambda c: -c[1])[:4]
        check(red > WIN_W * WIN_H // 2, f"{red} red pixels of {WIN_W * WIN_H}; the commonest colours: {commonest}")
        check(blue > 100, f"{blue} blue pixels (the logo); the commonest colours: {commonest}")
        print(f"{NAME}: xwd -id: {shot.width}x{shot.height}, {red} red (background) and {blue} blue (logo) pixels")

        root = x.run("xwd", "-root", "-silent")
        with open(os.path.join(work, "root.xwd"), "wb") as f:
            f.write(root)
        full = x_session.xwd_image.read_xwd(root)
        check((full.width, full.height) == (1280, 800),
              f"the root screenshot is {full.width}x{full.height}, not 1280x800")
        differ = sum(1 for px, py, p in shot.pixels() if full.pixel(WIN_X + px, WIN_Y + py) != p)
        check(differ == 0, f"{differ} pixels of the window differ between its own and the root's screenshot")
        print(f"{NAME}: xwd -root: {full.width}x{full.height}; the window's {WIN_W * WIN_H} pixels equal its own shot")
    finally:
        if logo and logo.poll() is None:
            logo.terminate()
            logo.wait(10)
        x.stop()
    print(f"{NAME}: PASS")


if __name__ == "__main__":
    x_session.run_main(NAME, main, 1, __doc__)
