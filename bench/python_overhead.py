#!/usr/bin/env python3
"""Speed of the Python module (a benchmark, not a test; figures in docs/python.md):

1. call overhead: ac.trim() and op.modes() through Python against the same C++ calls
   (TrimAircraft, Analyse: the facade's TrimAt, AnalyzeModes and the handling qualities) timed
   inside C++ (_flightsim.facade_seconds), per call: the fastest of interleaved rounds (the
   least disturbed by other processes on a shared machine) and their median, by the wall clock
   and by the thread's CPU time (which leaves out the time other processes hold the core);
2. sweep throughput: a 10,000-point grid (100 altitudes 8000..9980 m x 100 speeds 150..249 m/s,
   bench/bench_modes.cpp's BM_Sweep10000) by `flightsim sweep --json`, flightsim.sweep on local
   threads, and flightsim.sweep on a LocalCluster(n_workers=2, threads_per_worker=1).

Usage: .venv/bin/python bench/python_overhead.py [--rounds N] [--skip-sweep] [--chunk N]
"""

import argparse
import os
import pathlib
import statistics
import subprocess
import time

import flightsim
from flightsim import _flightsim

ROOT = pathlib.Path(__file__).resolve().parents[1]
PATH = ROOT / "data" / "b747-cruise.yaml"
EXE = ROOT / "build" / "bin" / "flightsim"
ALTITUDES = [8000.0 + 20.0 * i for i in range(100)]
SPEEDS = [150.0 + i for i in range(100)]


def per_call(function, repeat):
    """The seconds a call takes, over one round of `repeat` calls: (wall clock, this thread's
    CPU time)."""
    start, cpu_start = time.perf_counter(), time.thread_time()
    for _ in range(repeat):
        function()
    return ((time.perf_counter() - start) / repeat, (time.thread_time() - cpu_start) / repeat)


def overhead(rounds):
    ac = flightsim.load(PATH)
    op = ac.trim()
    repeat = 200
    load = os.getloadavg()[0]
    rows = []
    for name, python in (("trim", ac.trim), ("modes", op.modes)):
        native, through_python = [], []
        for _ in range(rounds):  # interleaved, so both see the same load
            wall, cpu = _flightsim.facade_seconds(ac._native, name, repeat)
            native.append((wall / repeat, cpu / repeat))
            through_python.append(per_call(python, repeat))
        rows.append((name, native, through_python))
    print(f"call overhead (per call; {rounds} interleaved rounds of {repeat} calls; machine load "
          f"{load:.1f} before, {os.getloadavg()[0]:.1f} after, {os.cpu_count()} cores)")
    print(f"  {'call':<6} {'clock':<5} {'':<7} {'C++ facade':>12} {'Python':>12} {'overhead':>12}")
    for name, native, through_python in rows:
        for clock, k in (("wall", 0), ("cpu", 1)):
            for statistic, f in (("min", min), ("median", statistics.median)):
                cxx = f(t[k] for t in native)
                py = f(t[k] for t in through_python)
                print(f"  {name:<6} {clock:<5} {statistic:<7} {cxx * 1e6:>9.1f} us "
                      f"{py * 1e6:>9.1f} us {(py - cxx) * 1e6:>9.1f} us")


def timed(function):
    start = time.perf_counter()
    result = function()
    return time.perf_counter() - start, result


def sweep(chunk):
    cli_args = [str(EXE), "sweep", str(PATH), "--altitude", "8000:9980:20", "--speed",
                "150:249:1", "--json"]
    cli, _ = timed(lambda: subprocess.run(cli_args, check=True, stdout=subprocess.DEVNULL))
    local, points = timed(lambda: flightsim.sweep(PATH, altitude=ALTITUDES, speed=SPEEDS))
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        client.run(lambda: None)  # workers up before the clock starts
        dask, distributed = timed(lambda: flightsim.sweep(
            PATH, altitude=ALTITUDES, speed=SPEEDS, client=client, chunk_altitudes=chunk))
    assert distributed == points and len(points) == 10000
    print(f"10,000-point sweep (machine load {os.getloadavg()[0]:.1f}, {os.cpu_count()} cores)")
    print(f"  flightsim sweep --json           {cli:7.2f} s")
    print(f"  flightsim.sweep, local threads   {local:7.2f} s  ({local / cli:.2f} x the CLI)")
    print(f"  flightsim.sweep, 2 Dask workers  {dask:7.2f} s  ({dask / cli:.2f} x the CLI; "
          f"chunks of {chunk} altitudes)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--skip-sweep", action="store_true")
    parser.add_argument("--chunk", type=int, default=50, help="altitudes per Dask task")
    args = parser.parse_args()
    overhead(args.rounds)
    if not args.skip_sweep:
        sweep(args.chunk)


if __name__ == "__main__":
    main()
