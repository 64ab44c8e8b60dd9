"""The desktop tests' plumbing: a private Xvfb for each test, input through xdotool (XTEST, as a
real mouse and keyboard arrive), screenshots through xwd, and polyvox run with its stdout read
line by line. Every test starts its own X server and stops it by PID, so tests never share a
display or leave one running; a missing Xvfb, xdotool or xwd is a failure with the tool's name
(and its Debian package), never a skip."""
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time

import xwd_image

SCREEN = "1280x800x24"
TOOLS = {"Xvfb": "xvfb", "xdotool": "xdotool", "xwd": "x11-apps"}
# After each pointer move: the app renders at about 10-20 frames a second under llvmpipe, and reads
# the pointer once a frame.
MOVE_PAUSE_S = 0.15
# How long a key or button is held: several frames, yet well under the X server's autorepeat delay
# (660 ms), so one press is one press.
HOLD_S = 0.25


class TestFailure(Exception):
    pass


def fail(name, message):
    print(f"{name}: FAIL: {message}", flush=True)
    sys.exit(1)


def require_tools():
    missing = [f"{tool} (Debian package {package})" for tool, package in TOOLS.items() if not shutil.which(tool)]
    if missing:
        raise TestFailure("missing " + ", ".join(missing) + "; scripts/packages.txt lists them")


class XServer:
    """Xvfb on a display it picks itself (-displayfd), for one test; stop() kills it by PID."""

    def __init__(self, log_path, screen=SCREEN):
        read_end, write_end = os.pipe()
        self.log = open(log_path, "w")
        self.process = subprocess.Popen(
            ["Xvfb", "-displayfd", str(write_end), "-screen", "0", screen, "-nolisten", "tcp"],
            pass_fds=(write_end,), stdout=self.log, stderr=subprocess.STDOUT)
        os.close(write_end)
        number = self._read_display(read_end)
        os.close(read_end)
        self.display = f":{number}"
        self.env = dict(os.environ, DISPLAY=self.display)
        self.env.pop("WAYLAND_DISPLAY", None)

    def _read_display(self, fd):
        text = b""
        deadline = time.monotonic() + 30
        os.set_blocking(fd, False)
        while b"\n" not in text:
            if self.process.poll() is not None:
                raise TestFailure(f"Xvfb exited with status {self.process.returncode} before naming its display "
                                  f"(see {self.log.name})")
            if time.monotonic() > deadline:
                self.stop()
                raise TestFailure("Xvfb named no display within 30 s")
            try:
                chunk = os.read(fd, 64)
                if not chunk:  # Xvfb closed the pipe without a number
                    time.sleep(0.05)
                text += chunk
            except BlockingIOError:
                time.sleep(0.05)
        return int(text.split(b"\n")[0])

    def stop(self):
        if self.process.poll() is None:
            os.kill(self.process.pid, signal.SIGTERM)
            try:
                self.process.wait(10)
            except subprocess.TimeoutExpired:
                os.kill(self.process.pid, signal.SIGKILL)
                self.process.wait()
        self.log.close()

    def run(self, *args, timeout=30):
        """Runs an X client (xdotool, xwd) on this display; its stdout as bytes, or TestFailure."""
        try:
            r = subprocess.run(list(args), env=self.env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               timeout=timeout)
        except subprocess.TimeoutExpired:
            raise TestFailure(f"{' '.join(args)} did not finish within {timeout} s")
        if r.returncode != 0:
            why = r.stderr.decode(errors="replace").strip()
            raise TestFailure(f"{' '.join(args)} exited with {r.returncode}: {why}")
        return r.stdout

    def xdotool(self, *args, timeout=30):
        return self.run("xdotool", *[str(a) for a in args], timeout=timeout).decode()

    def find_windows(self, name_regex, timeout=60):
        """The ids of the windows whose names match, waiting for one to appear (--sync)."""
        ids = self.xdotool("search", "--sync", "--name", name_regex, timeout=timeout).split()
        if not ids:
            raise TestFailure(f"no window named like {name_regex!r}")
        return [int(i) for i in ids]

    def find_window(self, name_regex, timeout=60):
        return self.find_windows(name_regex, timeout)[0]

    def window_geometry(self, wid):
        """(x, y, width, height) of a window on the screen."""
        text = self.xdotool("getwindowgeometry", "--shell", wid)
        values = dict(line.split("=", 1) for line in text.split() if "=" in line)
        return int(values["X"]), int(values["Y"]), int(values["WIDTH"]), int(values["HEIGHT"])

    def pointer(self):
        """(x, y) of the pointer on the screen."""
        text = self.xdotool("getmouselocation", "--shell")
        values = dict(line.split("=", 1) for line in text.split() if "=" in line)
        return int(values["X"]), int(values["Y"])

    def move(self, wid, x, y, pause=MOVE_PAUSE_S):
        self.xdotool("mousemove", "--window", wid, round(x), round(y))
        time.sleep(pause)

    def drag(self, wid, start, end, steps=40, button=1):
        """Presses at start, moves to end in small steps (one a frame or so), releases there."""
        self.move(wid, *start, pause=0.5)
        self.xdotool("mousedown", button)
        time.sleep(0.5)  # the press is a frame of its own, so the first step is not a long chord
        for n in range(1, steps + 1):
            t = n / steps
            self.move(wid, start[0] + (end[0] - start[0]) * t, start[1] + (end[1] - start[1]) * t, pause=0.2)
        time.sleep(0.3)
        self.xdotool("mouseup", button)
        time.sleep(0.3)

    def click(self, button=1, pause=0.5):
        """A click; buttons 1-3 are held for HOLD_S (see key), the wheel's 4 and 5 are events."""
        if button in (4, 5):
            self.xdotool("click", button)
        else:
            self.xdotool("mousedown", button)
            time.sleep(HOLD_S)
            self.xdotool("mouseup", button)
        time.sleep(pause)

    def key(self, keys, pause=1.0):
        """Presses a key combination (xdotool names: "2", "ctrl+z", "f") for HOLD_S, then releases it,
        to the window under focus. `xdotool key` alone releases within milliseconds, between two
        frames of an app that reads key state once a frame (polyvox's Esc did not see it)."""
        self.xdotool("keydown", keys)
        time.sleep(HOLD_S)
        self.xdotool("keyup", keys)
        time.sleep(pause)

    def screenshot(self, wid, save_as=None):
        data = self.run("xwd", "-id", str(wid), "-silent", timeout=60)
        if save_as:
            with open(save_as, "wb") as f:
                f.write(data)
        try:
            return xwd_image.read_xwd(data)
        except xwd_image.XwdError as e:
            raise TestFailure(f"xwd -id {wid}: {e}")


class App:
    """polyvox started with the given arguments on an XServer; its stdout and stderr are read by a
    thread into lines (and a log file), so the test can wait for the lines it needs."""

    def __init__(self, polyvox, args, xserver, log_path, config_home):
        if not os.access(polyvox, os.X_OK):
            raise TestFailure(f"{polyvox} is not an executable (build the polyvox target)")
        env = dict(xserver.env)
        env["XDG_CONFIG_HOME"] = config_home  # the menu's settings file, this test's own
        os.makedirs(config_home, exist_ok=True)
        self.lines, self.cond = [], threading.Condition()
        self.log = open(log_path, "w")
        self.command = [polyvox, *args]
        self.process = subprocess.Popen(self.command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                        text=True, errors="replace")
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self):
        for line in self.process.stdout:
            self.log.write(line)
            self.log.flush()
            with self.cond:
                self.lines.append(line.rstrip("\n"))
                self.cond.notify_all()
        with self.cond:
            self.cond.notify_all()

    def wait_for(self, pattern, timeout, after=0, what=None):
        """The first match of pattern (a regex) in a line from number `after` on, waiting up to
        timeout seconds; TestFailure with the log's tail when it does not come or polyvox ends.
        `what` names the line in that message (default: the pattern)."""
        regex = re.compile(pattern)
        what = what or f"a line like {pattern!r}"
        deadline = time.monotonic() + timeout
        seen = after
        with self.cond:
            while True:
                for line in self.lines[seen:]:
                    m = regex.search(line)
                    if m:
                        return m
                seen = len(self.lines)
                if self.process.poll() is not None and not self.reader.is_alive():
                    raise TestFailure(f"polyvox exited with status {self.process.returncode} before {what}; "
                                      "its last lines:\n" + self.tail())
                left = deadline - time.monotonic()
                if left <= 0:
                    raise TestFailure(f"no {what} within {timeout} s; polyvox's last lines:\n" + self.tail())
                self.cond.wait(min(left, 0.5))

    def line_count(self):
        with self.cond:
            return len(self.lines)

    def tail(self, n=15):
        with self.cond:
            return "\n".join("  | " + l for l in self.lines[-n:])

    def terminate(self, timeout=120):
        """SIGTERM to this polyvox (by PID); its exit status (143 is a clean stop)."""
        if self.process.poll() is None:
            os.kill(self.process.pid, signal.SIGTERM)
        try:
            self.process.wait(timeout)
        except subprocess.TimeoutExpired:
            os.kill(self.process.pid, signal.SIGKILL)
            self.process.wait()
            raise TestFailure(f"polyvox did not stop within {timeout} s of SIGTERM; killed")
        self.reader.join(10)
        self.log.close()
        return self.process.returncode

    def kill(self):
        if self.process.poll() is None:
            os.kill(self.process.pid, signal.SIGKILL)
            self.process.wait()


def run_main(name, main, arg_count, usage):
    """A test script's entry point: main(*argv) with arg_count arguments (else the usage); a
    TestFailure is reported as NAME: FAIL."""
    if len(sys.argv) != arg_count + 1:
        sys.exit(usage)
    try:
        main(*sys.argv[1:])
    except TestFailure as e:
        fail(name, e)
