#!/usr/bin/env python3
"""peers.py BUILD_DIR [--repeat N] [--jsbsim-peer DIR]

The rows of docs/performance.md's comparison, measured in one script on one machine: flightsim's
benchmarks (BUILD_DIR/bench/flightsim_bench) beside JSBSim flying the same aircraft file
(--jsbsim-peer, default ../shared/tools/jsbsim-peer beside the repository, its bench.py, when
the `jsbsim` module is installed), JSBSim's own load + FGTrim + FGLinearization of the 737 and one
run() of the c172x (tools/jsbsim_compare, JSBSim's fleet of the installed package), python-control
analysing the same pitch loop (when `control` is installed), and their ratios. Prints a Markdown
table. Install the peers into the project's .venv: `.venv/bin/pip install jsbsim control pyyaml`.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
JSBSIM_PEER = os.path.join(os.path.dirname(ROOT), 'shared', 'tools', 'jsbsim-peer')
ROWS = ('BM_HelpProcess|BM_TrimProcess|BM_ModesProcess|BM_TrimLevel|BM_LinearizeAndModes|'
        'BM_Simulate747Step600s$|BM_Simulate747Step600sBdf|BM_StepProcess|BM_FormatDigits|'
        'BM_LoopMarginsAndPoles|BM_JsbsimModesProcess|BM_JsbsimC172xStateDerivative')


def flightsim_figures(build_dir, repetitions):
    """name -> (real ms, cpu ms, counters), medians of the repetitions."""
    exe = os.path.join(build_dir, 'bench', 'flightsim_bench')
    out = subprocess.run([exe, f'--benchmark_filter={ROWS}', '--benchmark_format=json',
                          f'--benchmark_repetitions={repetitions}',
                          '--benchmark_report_aggregates_only=true'],
                         check=True, capture_output=True, text=True).stdout
    scale = {'ns': 1e-6, 'us': 1e-3, 'ms': 1.0, 's': 1e3}
    figures = {}
    for b in json.loads(out)['benchmarks']:
        if b.get('aggregate_name') != 'median':
            continue
        name = b['run_name'].split('/')[0]
        k = scale[b['time_unit']]
        counters = {c: b[c] for c in ('cpu_ms', 'steps', 'rhs') if c in b}
        figures[name] = (b['real_time'] * k, b['cpu_time'] * k, counters)
    return figures


def jsbsim_loop_ms(peer_dir, repeat):
    """JSBSim's bare loop, 600 s of the 747 at 120 Hz after an elevator step: median, ms."""
    try:
        import jsbsim  # noqa: F401
    except ImportError:
        return None
    out = os.path.join('/tmp', f'flightsim-peers-{os.getpid()}.json')
    subprocess.run([sys.executable, os.path.join(peer_dir, 'bench.py'),
                    os.path.join(ROOT, 'data', 'b747-cruise.yaml'), '--duration', '600',
                    '--repeat', str(repeat), '--json', out,
                    '--workdir', f'/tmp/flightsim-peers-jsb-{os.getpid()}'],
                   check=True, capture_output=True)
    with open(out) as f:
        result = json.load(f)
    os.remove(out)
    return 1e3 * result['tight']['median_s']


def jsbsim_fleet():
    """tools/jsbsim_compare's trim module (its Model sets JSBSim's root to the package's), or None
    without the `jsbsim` module."""
    try:
        sys.path.insert(0, ROOT)
        from tools.jsbsim_compare import trim
    except ImportError:
        return None
    return trim


# The 737 as BM_JsbsimModesProcess's `flightsim modes`: 5,000 ft, 250 KCAS, level.
JSBSIM_737 = "from tools.jsbsim_compare import trim; trim.timing('737', 5000.0, 250.0, 1)"


def jsbsim_737_ms(repeat):
    """JSBSim's load + FGTrim + FGLinearization of the 737 at 5,000 ft and 250 KCAS, ms: in process
    (tools/jsbsim_compare's timing, median of the runs' sums) and as a whole process (the
    interpreter's start-up and `import jsbsim` included, as flightsim's process has its own)."""
    trim = jsbsim_fleet()
    if trim is None:
        return None
    doc = trim.timing('737', 5000.0, 250.0, repeat)
    if not all(r['trimmed'] for r in doc['runs']):
        return None
    inside = statistics.median(r['whole_s'] + r['linearization_s'] for r in doc['runs'])
    walls = []
    for _ in range(repeat):
        start = time.perf_counter()
        subprocess.run([sys.executable, '-c', JSBSIM_737], cwd=ROOT, check=True,
                       capture_output=True)
        walls.append(time.perf_counter() - start)
    return 1e3 * inside, 1e3 * statistics.median(walls)


def jsbsim_c172x_run_us(repeat, steps=20000):
    """One FGFDMExec::run() of the c172x trimmed at 5,000 ft and 90 KCAS (every model once and
    one integration step at 120 Hz, from Python: the binding's call, about 0.1 us, included), us:
    median over `repeat` loops of `steps` calls."""
    trim = jsbsim_fleet()
    if trim is None:
        return None
    point, m = trim.trim_point('c172x', 5000.0, 90.0)
    if not point['trimmed']:
        return None
    run = m.fdm.run
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        for _ in range(steps):
            run()
        times.append((time.perf_counter() - start) / steps)
    return 1e6 * statistics.median(times)


def python_control_ms(repeat):
    """python-control on bench_loop.cpp's loop: every margin and the closed-loop poles, ms."""
    try:
        import control
    except ImportError:
        return None
    import numpy as np
    # Etkin & Reid's 747 (tests/linear_systems.hpp), theta / elevator; PID kp -2, ki -0.5, kd -1
    # with the derivative filter 0.01 s, actuator lag 0.1 s; 1 + L = 0 with L = C A G (loop.hpp,
    # negative feedback).
    a = np.array([[-0.006868, 0.01395, 0, -32.2], [-0.09055, -0.3151, 773.98, 0],
                  [0.0001187, -0.001026, -0.4285, 0], [0, 0, 1, 0]])
    b = np.array([[-0.000187], [-17.85], [-1.158], [0]])
    c = np.array([[0, 0, 0, 1.0]])
    plant = control.ss(a, b, c, 0)
    s = control.tf('s')
    pid = -2.0 - 0.5 / s - 1.0 * s / (0.01 * s + 1)
    loop = pid * (1 / (0.1 * s + 1)) * control.ss2tf(plant)
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        control.stability_margins(loop, returnall=True)
        control.feedback(loop, 1).poles()
        times.append(time.perf_counter() - start)
    return 1e3 * statistics.median(times)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('build_dir')
    ap.add_argument('--repeat', type=int, default=5)
    ap.add_argument('--jsbsim-peer', default=JSBSIM_PEER)
    args = ap.parse_args(argv)
    fs = flightsim_figures(args.build_dir, args.repeat)
    jsb = jsbsim_loop_ms(args.jsbsim_peer, args.repeat)
    pyc = python_control_ms(200)
    j737 = jsbsim_737_ms(args.repeat)
    jrun = jsbsim_c172x_run_us(args.repeat)
    print('| benchmark | wall, ms | CPU, ms | peer, ms | peer / flightsim |')
    print('|---|---|---|---|---|')
    for name, (real, cpu, counters) in fs.items():
        cpu = counters.get('cpu_ms', cpu)  # a process: the child's CPU time
        peer = None
        if name in ('BM_Simulate747Step600s', 'BM_StepProcess') and jsb is not None:
            peer = ('JSBSim loop, 120 Hz', jsb)
        if name == 'BM_LoopMarginsAndPoles' and pyc is not None:
            peer = ('python-control', pyc)
        if name == 'BM_JsbsimModesProcess' and j737 is not None:
            peer = ('JSBSim load + FGTrim + FGLinearization, whole process '
                    f'(in process {j737[0]:.3g})', j737[1])
        if name == 'BM_JsbsimC172xStateDerivative' and jrun is not None:
            peer = ('JSBSim run()', 1e-3 * jrun)  # the table's unit is ms
        cells = f'{peer[0]}: {peer[1]:.3g} | {peer[1] / real:.3g}' if peer else '— | —'
        print(f'| `{name}` | {real:.4g} | {cpu:.4g} | {cells} |')
    return 0


if __name__ == '__main__':
    sys.exit(main())
