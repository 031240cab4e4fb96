"""examples/python/*.py print what the command line computes, and examples/notebooks/tour.ipynb
runs from top to bottom (nbclient), so neither can rot."""

import csv
import io
import subprocess
import sys

import pytest

from conftest import DATA, ROOT, cli_json, run_cli

EXAMPLES = ROOT / "examples" / "python"
B747 = DATA / "b747-cruise.yaml"


def run_example(name, *args):
    p = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)],
                       capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert p.returncode == 0, p.stderr
    return p.stdout.splitlines()


def test_every_example_has_a_test():
    tested = {"trim_and_modes.py", "step_compare.py", "dask_sweep.py", "monte_carlo.py"}
    assert {p.name for p in EXAMPLES.glob("*.py")} == tested


@pytest.mark.parametrize("name", ["b747-cruise.yaml", "b747-derivatives.yaml"])
def test_trim_and_modes_prints_the_modes_of_modes_json(name):
    lines = run_example("trim_and_modes.py", DATA / name)
    expected = cli_json("modes", DATA / name)
    modes = expected["longitudinal"]["modes"] + expected["lateral"]["modes"]
    assert lines[0] == expected["aircraft"]
    rows = lines[-len(modes):]
    for line, mode in zip(rows, modes):
        fields = line.split()
        assert fields[0] == mode["name"]
        assert fields[3] == f"{mode['omega_n']:.6f}"
        assert fields[4] == f"{mode['zeta']:.4f}"
    if expected["trim"]:
        assert f"throttle {expected['trim']['throttle']:.6f}" in lines[1]


def test_step_compare_prints_the_largest_differences_of_the_cli_csv():
    lines = run_example("step_compare.py", 2)
    status, out, err = run_cli("step", B747, "--input", "elevator", "--amplitude", 2,
                               "--duration", 120, "--compare", "--csv", "-")
    assert status == 0, err
    rows = list(csv.DictReader(io.StringIO(out)))
    assert lines[0].startswith(f"{len(rows)} samples, 120 s, columns t, x, y, z, u ... lin_altitude")
    for line in lines[2:]:
        name, largest, t, excursion = line.split()
        signal = [float(r[name]) for r in rows]
        diffs = [abs(float(r["lin_" + name]) - v) for r, v in zip(rows, signal)]
        # The example prints 6 significant digits (%.6g: within 5e-6 relative of the value);
        # the CSV's 10-digit rounding (1e-6 m of the altitude's 12192 m, 1e-11 rad of theta) is
        # far below that for these differences (>= 0.03 rad, 100 m) and excursions.
        assert float(largest) == pytest.approx(max(diffs), rel=5e-6), name
        # The time, printed to 0.01 s (%.2f), of the CSV's row of the largest difference.
        assert float(t) == pytest.approx(float(rows[diffs.index(max(diffs))]["t"]), abs=0.005), name
        assert float(excursion) == pytest.approx(max(abs(v - signal[0]) for v in signal),
                                                 rel=5e-6), name


def test_dask_sweep_prints_the_cli_sweep():
    lines = run_example("dask_sweep.py")
    assert lines[0] == "16 points on 2 Dask workers, identical to the local sweep: True"
    points = cli_json("sweep", B747, "--altitude", "6000:12000:2000", "--speed",
                      "200:260:20")["points"]
    for line, p in zip(lines[2:], points):
        sp = next(m for m in p["modes"] if m["name"] == "short_period")
        assert line.split() == [f"{p['condition']['altitude']:.0f}",
                                f"{p['condition']['speed']:.0f}", f"{p['trim']['alpha']:.6f}",
                                f"{sp['omega_n']:.5f}", f"{sp['zeta']:.4f}"]
    assert len(lines) == 2 + len(points)


def test_monte_carlo_prints_level_fractions_and_draws_histograms(tmp_path):
    plot = tmp_path / "mc.png"
    lines = run_example("monte_carlo.py", "--samples", 60, "--batch", 15, "--seed", 3,
                        "--plot", plot)
    assert lines[0].startswith("60 samples (seed 3), ") and lines[0].endswith(" trimmed, on 2 Dask workers")
    modes = cli_json("modes", B747)
    nominal = {m["name"]: m for m in modes["longitudinal"]["modes"] + modes["lateral"]["modes"]}
    for line, name in zip(lines[1:3], ("short_period", "dutch_roll")):
        fields = line.split()
        assert fields[0] == name and fields[1:3] == ["Level", "1"]
        assert 0 <= float(fields[3]) <= 100
        # The scatter is of 5-15 %: the mean damping stays within 20 % of the nominal one.
        assert float(fields[6]) == pytest.approx(nominal[name]["zeta"], rel=0.2)
    assert lines[3] == f"histograms: {plot}" and plot.stat().st_size > 10000
    # The same seed draws the same samples: the run repeats itself exactly.
    assert run_example("monte_carlo.py", "--samples", 60, "--batch", 30, "--seed", 3) == lines[:3]


def test_the_tour_notebook_runs():
    import nbclient
    import nbformat

    path = ROOT / "examples" / "notebooks" / "tour.ipynb"
    notebook = nbformat.read(path, as_version=4)
    nbclient.NotebookClient(notebook, timeout=300, kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}}).execute()
    text = "\n".join(o.get("text", "") for c in notebook.cells if c.cell_type == "code"
                     for o in c.get("outputs", []))
    images = sum("image/png" in o.get("data", {}) for c in notebook.cells
                 if c.cell_type == "code" for o in c.get("outputs", []))
    loop = cli_json("loop", B747, "--input", "elevator", "--output", "theta", "--pid",
                    "-2,-0.5,-1", "--actuator-lag", "0.1")
    assert f"phase margin {loop['open_loop']['phase_margin_deg']:.2f} deg, stable True" in text
    assert "16 points" in text
    assert images >= 3  # the step, the Bode plot and the sweep
