#!/usr/bin/env python3
"""Binding overhead of railvib.simulate against the `railvib simulate` CLI
on the same study (docs/python.md, "Overhead").

    PYTHONPATH=build/python python3 benchmarks/python_overhead.py [STUDY] [--repeat N] [--cli build/bin/railvib]

Both sides run the same library call, coupled::simulate(study, observer);
the script reports, for each side, the best of N runs (the machine is shared:
the minimum is the least disturbed):
  - cli:      the whole `railvib simulate STUDY --no-plot` process (start-up,
              load, plugins, run, CSV writing into a temporary folder);
  - python:   Study.load + railvib.simulate in this interpreter (import done);
  - overhead: python / cli - 1 (negative: the binding is faster, it writes no CSV).
Runs alternate CLI and Python so that load changes hit both alike.
"""
import argparse
import os
import pathlib
import subprocess
import tempfile
import time

import railvib

ROOT = pathlib.Path(__file__).resolve().parents[1]


def default_study():
    power_car = ROOT / "benchmarks" / "studies" / "power-car.toml"
    return power_car if power_car.exists() else ROOT / "examples" / "thalys-mevergnies" / "C.toml"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("study", nargs="?", type=pathlib.Path, default=default_study())
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--cli", type=pathlib.Path, default=ROOT / "build" / "bin" / "railvib")
    args = parser.parse_args()

    cli_s, py_s = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(args.repeat):
            t0 = time.perf_counter()
            subprocess.run([str(args.cli), "simulate", str(args.study), "--no-plot", "-o", os.path.join(tmp, f"run{i}")],
                           check=True, stdout=subprocess.DEVNULL)
            cli_s.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            run = railvib.simulate(railvib.Study.load(args.study))
            py_s.append(time.perf_counter() - t0)
    cli, py = min(cli_s), min(py_s)
    print(f"study: {args.study}")
    print(f"run: {run!r}")
    print(f"cli    best {cli:.3f} s  (all: {', '.join(f'{t:.3f}' for t in cli_s)})")
    print(f"python best {py:.3f} s  (all: {', '.join(f'{t:.3f}' for t in py_s)})")
    print(f"overhead {100 * (py / cli - 1):+.1f} %")
    with open("/proc/loadavg") as f:
        print(f"load average: {f.read().split()[0]} on {os.cpu_count()} cores")


if __name__ == "__main__":
    main()
