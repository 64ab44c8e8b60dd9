#!/usr/bin/python3
"""Turns Google Benchmark JSON files into docs/benchmarks.md.

Usage: bench_report.py --out docs/benchmarks.md build/release/bench/*.json

Everything from a `<!-- notes -->` line onwards in the existing output file is carried over, so
people can keep observations next to the generated tables.
"""
import argparse
import datetime
import json
import os
import pathlib
import subprocess

NOTES_MARKER = "<!-- notes -->"

# Fields Google Benchmark writes for every run; anything else on a run is a user counter.
STANDARD_KEYS = {
    "name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
    "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit",
    "aggregate_name", "aggregate_unit", "label", "error_occurred", "error_message", "big_o",
    "rms", "complexity_n",
}


def read_first(path, prefix):
    try:
        with open(path) as f:
            for line in f:
                if line.startswith(prefix):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return None


def memory_text():
    kib = read_first("/proc/meminfo", "MemTotal")
    if not kib:
        return "unknown"
    return f"{int(kib.split()[0]) / (1024 * 1024):.1f} GiB"


def opencl_devices(contexts):
    """cl_platform/cl_device from the benchmarks' own context, else whatever `clinfo -l` lists."""
    found = []
    for ctx in contexts:
        device = ctx.get("cl_device")
        if device:
            platform = ctx.get("cl_platform")
            entry = f"{device} ({platform})" if platform else device
            if entry not in found:
                found.append(entry)
    if found:
        return found
    try:
        listing = subprocess.run(["clinfo", "-l"], capture_output=True, text=True, timeout=30).stdout
    except (OSError, subprocess.SubprocessError):
        return ["unknown (clinfo not available)"]
    # clinfo -l prints "Platform #0: <name>" followed by indented "Device #0: <name>" lines.
    platform = None
    for line in listing.splitlines():
        text = line.strip(" `-+|")
        label, _, name = text.partition(": ")
        if label.startswith("Platform #"):
            platform = name
        elif label.startswith("Device #"):
            found.append(f"{name} ({platform})" if platform else name)
    return found or ["none found by clinfo"]


def si(value):
    for factor, suffix in ((1e9, "G"), (1e6, "M"), (1e3, "k")):
        if abs(value) >= factor:
            return f"{value / factor:.3g}{suffix}"
    return f"{value:.3g}"


def counter_text(key, value):
    if not isinstance(value, (int, float)):
        return str(value)
    if key == "bytes_per_second":
        for factor, suffix in ((2**30, "GiB/s"), (2**20, "MiB/s"), (2**10, "KiB/s")):
            if value >= factor:
                return f"{value / factor:.3g} {suffix}"
        return f"{value:.3g} B/s"
    if key.endswith("_per_second"):
        return f"{si(value)}/s"
    return si(value)


def time_text(value, unit):
    digits = 0 if value >= 100 else 1 if value >= 10 else 3
    return f"{value:.{digits}f} {unit}"


def escape(text):
    return str(text).replace("|", "\\|")


def table(runs):
    counters = []
    for run in runs:
        for key in run:
            if key not in STANDARD_KEYS and key not in counters:
                counters.append(key)
    has_label = any(run.get("label") for run in runs)
    head = ["Benchmark", "Real time", "CPU time", "Iterations"] + counters + (["Label"] if has_label else [])
    lines = ["| " + " | ".join(head) + " |", "|" + "|".join(["---"] + ["---:"] * (len(head) - 1)) + "|"]
    for run in runs:
        name = escape(run["name"])
        if run.get("error_occurred"):
            cells = [name, "error: " + escape(run.get("error_message", "")), "", ""] + [""] * len(counters)
        else:
            unit = run.get("time_unit", "ns")
            cells = [name, time_text(run["real_time"], unit), time_text(run["cpu_time"], unit),
                     str(run.get("iterations", ""))]
            cells += [escape(counter_text(c, run[c])) if c in run else "" for c in counters]
        if has_label:
            cells.append(escape(run.get("label", "")))
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def kept_notes(path):
    try:
        text = path.read_text()
    except OSError:
        return None
    index = text.find(NOTES_MARKER)
    return text[index:] if index >= 0 else None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, type=pathlib.Path)
    parser.add_argument("--build", help="how the benchmarks were built, e.g. 'release preset (RelWithDebInfo)'")
    parser.add_argument("json", nargs="+", type=pathlib.Path)
    args = parser.parse_args()

    reports = [(p.stem, json.loads(p.read_text())) for p in sorted(args.json)]
    contexts = [r.get("context", {}) for _, r in reports]

    cpu = read_first("/proc/cpuinfo", "model name") or "unknown CPU"
    lines = [
        "# Benchmarks",
        "",
        "Generated by `scripts/bench` (tables are rewritten on every run; add notes at the end).",
        "",
        f"- Date: {datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')}",
        f"- CPU: {cpu}, {os.cpu_count()} logical cores",
        f"- Memory: {memory_text()}",
    ]
    for device in opencl_devices(contexts):
        lines.append(f"- OpenCL device: {device}")
    if args.build:
        lines.append(f"- Build: {args.build}")

    for name, report in reports:
        lines += ["", f"## {name}", ""]
        ctx = report.get("context", {})
        if ctx.get("cl_device"):
            lines += [f"OpenCL device: {ctx['cl_device']}", ""]
        runs = report.get("benchmarks", [])
        lines += table(runs) if runs else ["(no benchmarks ran)"]

    notes = kept_notes(args.out) or f"{NOTES_MARKER}\n## Notes\n\n"
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text("\n".join(lines) + "\n\n" + notes)


if __name__ == "__main__":
    main()
