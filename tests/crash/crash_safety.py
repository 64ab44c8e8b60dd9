#!/usr/bin/python3
"""Crash safety (issue 14, ctest crash_safety): killing polyvox loses at most what came after its
last autosave, and SIGTERM loses nothing.

Usage: crash_safety.py POLYVOX OPENER TIMELINE EMPTY_TIMELINE WORK_DIR

`polyvox replay TIMELINE --fps 10 --autosave 1 --documents DIR` paints the timeline's strokes; its
autosave runs on timeline time, so the frames it saves after are the same every run, and it prints
"polyvox: autosave after N frames: wrote PATH" each time. The test
  1. runs it once to the end (the autosave frames; status 0);
  2. kills it with SIGKILL at random points (after a random number of autosaves, plus a random
     delay) and checks that the recovery file opens and holds exactly the painting after its last
     reported autosave: its voxels (OPENER, polyvox_crash_open, opens every file as polyvox does,
     in one process, and writes the CSV --voxels writes) equal those of a run stopped there with
     --frames N. (A kill between the file's rename and its
     line may leave the next autosave's painting instead; that is accepted too.) Before any autosave
     there must be no recovery file;
  3. sends SIGTERM at random points and checks the status (143), the line naming the recovery file,
     and that both the --voxels output and the recovery file equal the painting at the frame it
     stopped after ("stopping after N frames").
Seeded from $CRASH_SEED when set (the seed is printed either way). Fails, never skips, when
anything it needs is missing."""
import concurrent.futures
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time

FPS = "10"
AUTOSAVE = "1"
SIZE = "64x48"
KILLS = 3
TERMS = 2

AUTOSAVE_LINE = re.compile(r"^polyvox: autosave after (\d+) frames: wrote (.*)$")
STOPPED_LINE = re.compile(r"^polyvox: SIGTERM received; stopping after (\d+) frames$")
REPLAYED_LINE = re.compile(r"^polyvox: replayed (\d+) frames of ")
RECOVERY_LINE = re.compile(r"^polyvox: (saved the painting to the recovery file|the recovery file) (\S+)")
UNCHANGED_LINE = re.compile(r"^polyvox: the painting has not changed; no recovery file written \(it would be (.*)\)$")


def fail(message):
    print(f"crash_safety: FAIL: {message}", flush=True)
    sys.exit(1)


class Test:
    def __init__(self, polyvox, opener, timeline, empty, work):
        self.polyvox, self.opener, self.timeline, self.empty, self.work = polyvox, opener, timeline, empty, work
        self.env = dict(os.environ)
        self.env.setdefault("POCL_CACHE_DIR", os.path.join(work, "pocl-cache"))
        self.refs = {}
        self.refs_lock = threading.Lock()
        self.count = 0
        self.count_lock = threading.Lock()

    def folder(self, name):
        with self.count_lock:
            self.count += 1
            path = os.path.join(self.work, f"{self.count:02d}-{name}")
        shutil.rmtree(path, ignore_errors=True)  # left by an earlier run that was stopped
        os.makedirs(path, exist_ok=True)
        return path

    def replay(self, folder, *extra):
        return [self.polyvox, "replay", self.timeline, "--fps", FPS, "--size", SIZE, "--autosave", AUTOSAVE,
                "--documents", os.path.join(folder, "documents"), *extra]

    def run(self, args, folder, what):
        with open(os.path.join(folder, "log.txt"), "w") as log:
            r = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=self.env,
                               timeout=240)
            log.write(r.stdout)
        if r.returncode != 0:
            fail(f"{what} exited with {r.returncode}: {' '.join(args)}\n{r.stdout[-3000:]}")
        return r.stdout

    def run_to_signal(self, folder, sig, autosaves_first, delay, *extra):
        """Starts the replay, waits for `autosaves_first` autosave lines and `delay` seconds, sends
        `sig`; returns (status, output lines)."""
        args = self.replay(folder, *extra)
        proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=self.env)
        lines, seen, ready = [], [0], threading.Event()

        def read():
            for line in proc.stdout:
                lines.append(line.rstrip("\n"))
                if AUTOSAVE_LINE.match(lines[-1]):
                    seen[0] += 1
                    if seen[0] >= autosaves_first:
                        ready.set()
            ready.set()  # ended on its own

        reader = threading.Thread(target=read)
        reader.start()
        if autosaves_first > 0:
            ready.wait(240)
        time.sleep(delay)
        sent = proc.poll() is None
        if sent:
            proc.send_signal(sig)  # this test's own child, by PID
        status = proc.wait(240)
        reader.join()
        with open(os.path.join(folder, "log.txt"), "w") as log:
            log.write("\n".join(lines) + "\n")
        return status, lines, sent

    def reference(self, frames):
        """The voxels (sorted CSV lines) of a run stopped after `frames` frames."""
        with self.refs_lock:
            if frames not in self.refs:
                self.refs[frames] = concurrent.futures.Future()
                mine = True
            else:
                mine = False
            future = self.refs[frames]
        if mine:
            try:
                if frames == 0:  # nothing ticked: the empty canvas
                    future.set_result(self.open_scene(None))
                else:
                    folder = self.folder(f"reference-{frames}")
                    csv = os.path.join(folder, "voxels.csv")
                    self.run(self.replay(folder, "--frames", str(frames), "--voxels", csv), folder,
                             f"the reference run of {frames} frames")
                    future.set_result(read_voxels(csv))
            except BaseException as e:  # noqa: BLE001 - handed to whoever waits
                future.set_exception(e)
        return future.result()

    def open_scene(self, scene):
        """The voxels of polyvox's empty canvas (scene None), or of a scene file polyvox opens."""
        folder = self.folder("open")
        csv = os.path.join(folder, "voxels.csv")
        args = [self.polyvox, "replay", self.empty, "--documents", os.path.join(folder, "documents"),
                "--voxels", csv, "--size", SIZE]
        if scene:
            args += ["--scene", scene]
        self.run(args, folder, f"opening {scene or 'the empty canvas'}")
        return read_voxels(csv)

    def open_scenes(self, scenes):
        """The voxels of each scene file, all opened by one OPENER process."""
        if not scenes:
            return {}
        folder = self.folder("open")
        csvs = [os.path.join(folder, f"{i}.csv") for i in range(len(scenes))]
        self.run([self.opener] + [x for pair in zip(scenes, csvs) for x in pair], folder,
                 "opening the recovery files")
        return {scene: read_voxels(csv) for scene, csv in zip(scenes, csvs)}


def read_voxels(path):
    if not os.path.exists(path):
        fail(f"{path} was not written")
    with open(path) as f:
        return sorted(line for line in f.read().splitlines() if line and line[0].isdigit())


def describe(a, b):
    return f"{len(a)} voxels vs {len(b)}; {len(set(a) ^ set(b))} differ"


def main(argv):
    if len(argv) != 6:
        fail("usage: crash_safety.py POLYVOX OPENER TIMELINE EMPTY_TIMELINE WORK_DIR")
    polyvox, opener, timeline, empty, work = argv[1:]
    for path in (timeline, empty):
        if not os.path.isfile(path):
            fail(f"{path} is missing")
    for path in (polyvox, opener):
        if not (os.path.isfile(path) and os.access(path, os.X_OK)):
            fail(f"{path} is not built")
    # A folder of this run's own under WORK_DIR: two runs at once (two ctest in one build) must not
    # share files. Kept when the test fails, removed when it passes.
    os.makedirs(work, exist_ok=True)
    work = tempfile.mkdtemp(prefix="run-", dir=work)
    print(f"crash_safety: files in {work}", flush=True)
    seed = int(os.environ.get("CRASH_SEED", random.randrange(1 << 30)))
    print(f"crash_safety: seed {seed} (set CRASH_SEED to repeat)", flush=True)
    rng = random.Random(seed)
    t = Test(polyvox, opener, timeline, empty, work)
    t0 = time.monotonic()
    # Three at a time on two cores: much of a start is waiting (the OpenCL runtime, EGL).
    pool = concurrent.futures.ThreadPoolExecutor(max_workers=3)

    # 1. The whole painting, uninterrupted.
    def full():
        folder = t.folder("full")
        csv = os.path.join(folder, "voxels.csv")
        out = t.run(t.replay(folder, "--voxels", csv), folder, "the uninterrupted run")
        saves = [int(m.group(1)) for m in map(AUTOSAVE_LINE.match, out.splitlines()) if m]
        frames = [int(m.group(1)) for m in map(REPLAYED_LINE.match, out.splitlines()) if m]
        if len(saves) < 3 or not frames:
            fail(f"the uninterrupted run autosaved after {saves} frames and said {frames}; the test needs "
                 "at least 3 autosaves (its log: " + folder + "/log.txt)")
        with t.refs_lock:
            t.refs.setdefault(frames[0], concurrent.futures.Future()).set_result(read_voxels(csv))
        return saves, frames[0]

    full_run = pool.submit(full)

    # 2. and 3. Signals at random points: after 1..3 autosaves (SIGTERM: 0..3), then up to 1.5 s
    # (after none: 3 to 6 s from the start, which may be before the first frame).
    def signalled(sig, k, after, delay):
        folder = t.folder(f"{'kill' if sig == signal.SIGKILL else 'term'}-{k}")
        csv = os.path.join(folder, "voxels.csv")
        status, lines, sent = t.run_to_signal(folder, sig, after, delay, "--voxels", csv)
        return dict(sig=sig, folder=folder, csv=csv, after=after, delay=delay, status=status, lines=lines,
                    sent=sent)

    def point(first):  # (autosaves to wait for, then seconds), drawn here so the seed repeats them
        after = rng.randrange(first, 4)
        return after, rng.uniform(0.0, 1.5) if after > 0 else rng.uniform(3.0, 6.0)

    runs = [pool.submit(signalled, signal.SIGKILL, k, *point(1)) for k in range(KILLS)]
    runs += [pool.submit(signalled, signal.SIGTERM, k, *point(0)) for k in range(TERMS)]
    saves, total = full_run.result()
    print(f"crash_safety: the painting: {total} frames, autosaves after {saves} frames "
          f"({time.monotonic() - t0:.0f} s)", flush=True)

    checks = []
    for future in runs:
        r = future.result()
        recovery = os.path.join(r["folder"], "documents", "recovery.pvox")
        reported = [int(m.group(1)) for m in map(AUTOSAVE_LINE.match, r["lines"]) if m]
        where = f"{r['folder']} (after {r['after']} autosaves + {r['delay']:.2f} s)"
        if reported != saves[:len(reported)]:
            fail(f"{where}: autosaves after {reported} frames, not a prefix of {saves}")
        if r["sig"] == signal.SIGKILL:
            if r["status"] == 0:
                print(f"crash_safety: {where}: ended before the kill; checked as a whole run", flush=True)
            elif r["status"] != -signal.SIGKILL:
                fail(f"{where}: status {r['status']} after SIGKILL")
            if not reported:
                if os.path.exists(recovery):
                    # Killed between the first autosave's rename and its line.
                    checks.append((where, "recovery file", ("scene", recovery), [saves[0]]))
                else:
                    print(f"crash_safety: {where}: killed before the first autosave: no recovery file, "
                          "nothing promised", flush=True)
                continue
            if not os.path.exists(recovery):
                fail(f"{where}: autosaved after {reported[-1]} frames, but there is no {recovery}")
            allowed = [reported[-1]] + saves[len(reported):len(reported) + 1]
            if r["status"] == 0:  # whole: the exit's own save may hold the last frames too
                allowed.append(total)
            checks.append((where, "recovery file", ("scene", recovery), allowed))
        elif not r["sent"]:
            # The replay ran faster than the drawn moment (a quick machine, or the last autosave's
            # wait ended near the end): a whole run, which must exit 0 with every frame painted.
            print(f"crash_safety: {where}: ended before the signal; checked as a whole run", flush=True)
            if r["status"] != 0:
                fail(f"{where}: an unsignalled run exited with {r['status']}")
            checks.append((where, "--voxels output", ("csv", r["csv"]), [total]))
            if os.path.exists(recovery):
                checks.append((where, "recovery file", ("scene", recovery), [saves[-1], total]))
        else:
            stopped = [int(m.group(1)) for m in map(STOPPED_LINE.match, r["lines"]) if m]
            if not stopped:  # the signal came after the last frame
                stopped = [int(m.group(1)) for m in map(REPLAYED_LINE.match, r["lines"]) if m]
            if r["status"] != 128 + signal.SIGTERM or not stopped:
                fail(f"{where}: SIGTERM gave status {r['status']} (want 143) and the lines\n  " +
                     "\n  ".join(r["lines"][-12:]))
            frames = stopped[0]
            checks.append((where, "--voxels output", ("csv", r["csv"]), [frames]))
            named = [m.group(2) for m in map(RECOVERY_LINE.match, r["lines"]) if m]
            unchanged = [m.group(1) for m in map(UNCHANGED_LINE.match, r["lines"]) if m]
            if named and named[0] == recovery and os.path.exists(recovery):
                checks.append((where, "recovery file", ("scene", recovery), [frames]))
            elif unchanged and unchanged[0] == recovery and not os.path.exists(recovery):
                # Nothing painted yet: then the painting at that frame is the empty canvas.
                checks.append((where, "(unchanged) painting", ("reference", 0), [frames]))
            else:
                fail(f"{where}: stopped after {frames} frames, but no line names the recovery file {recovery} "
                     f"(named: {named}, unchanged: {unchanged}) or it is missing")

    # The recovery files (one process) and the references of the first frames allowed, together.
    scenes = sorted({what[1] for _, _, what, _ in checks if what[0] == "scene"})
    opened = pool.submit(t.open_scenes, scenes)
    for frames in sorted({allowed[0] for _, _, _, allowed in checks}):
        pool.submit(t.reference, frames)
    opened = opened.result()

    def check(item):
        where, what, (kind, source), allowed = item
        got = opened[source] if kind == "scene" else read_voxels(source) if kind == "csv" else t.reference(source)
        for frames in allowed:
            want = t.reference(frames)
            if got == want:
                return f"crash_safety: {where}: the {what} holds the painting after {frames} frames " \
                       f"({len(got)} voxels)"
        want = t.reference(allowed[0])
        fail(f"{where}: the {what} is not the painting after {allowed} frames: {describe(got, want)}")

    for line in pool.map(check, checks):
        print(line, flush=True)
    pool.shutdown()
    shutil.rmtree(work, ignore_errors=True)
    print(f"crash_safety: PASS ({KILLS} kills, {TERMS} SIGTERMs, {time.monotonic() - t0:.0f} s)", flush=True)


if __name__ == "__main__":
    main(sys.argv)
