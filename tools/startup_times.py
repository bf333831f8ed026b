#!/usr/bin/env python3
"""How long strider takes to start: a few commands that write no image and one
that writes a PNG, each timed as a whole process, ten runs after one warm-up,
with two binaries in turn (A B A B ...), their fastest and median wall time,
the resident memory /usr/bin/time -v reports, and the median ratio.

    tools/startup_times.py OLD_STRIDER NEW_STRIDER [--runs N]

Run it from the repository root (it reads scenes/demo.toml); docs/build.md
quotes its table."""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time


def wall(cmd):
    start = time.perf_counter()
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def resident_mb(cmd):
    out = subprocess.run(["/usr/bin/time", "-v"] + cmd, capture_output=True, text=True).stderr
    found = re.search(r"Maximum resident set size \(kbytes\): (\d+)", out)
    return int(found.group(1)) / 1024 if found else float("nan")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("old")
    p.add_argument("new")
    p.add_argument("--runs", type=int, default=10)
    a = p.parse_args()
    if not os.path.exists("scenes/demo.toml"):
        sys.exit("startup_times.py: run it from the repository root (scenes/demo.toml)")
    tmp = tempfile.mkdtemp()
    commands = [
        ("strider --help", ["--help"]),
        ("strider control scenes/demo.toml", ["control", "scenes/demo.toml"]),
        ("strider control scenes/demo.toml --plot c.png", ["control", "scenes/demo.toml", "--plot", os.path.join(tmp, "c.png")]),
        ("strider synth scenes/demo.toml -o demo.npz", ["synth", "-q", "scenes/demo.toml", "-o", os.path.join(tmp, "demo.npz")]),
    ]
    print(f"| command | {a.old}: fastest / median, resident | {a.new}: fastest / median, resident | median old / new |")
    print("|---|---|---|---|")
    for label, args in commands:
        old, new = [a.old] + args, [a.new] + args
        wall(old), wall(new)  # warm-up: page cache, the control-range cache
        t_old, t_new = [], []
        for _ in range(a.runs):
            t_old.append(wall(old))
            t_new.append(wall(new))
        cells = []
        for t, cmd in ((t_old, old), (t_new, new)):
            cells.append(f"{min(t) * 1000:.0f} / {statistics.median(t) * 1000:.0f} ms, {resident_mb(cmd):.0f} MB")
        ratio = statistics.median(t_old) / statistics.median(t_new)
        print(f"| `{label}` | {cells[0]} | {cells[1]} | {ratio:.2f}x |")


if __name__ == "__main__":
    main()
