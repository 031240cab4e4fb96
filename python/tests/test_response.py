"""Time responses as DataFrames against the command line's CSV (`step`, `impulse`, `doublet`,
`sim`, with --linear and --compare), and their errors."""

import concurrent.futures
import csv
import gc
import io
import math

import pytest

import flightsim
from conftest import DATA, run_cli

# The CSV's columns (docs/cli/response.md), and --compare's lin_* after them.
COLUMNS = ("t,x,y,z,u,v,w,p,q,r,phi,theta,psi,V,alpha,beta,altitude,"
           "elevator,aileron,rudder,throttle").split(",")
LINEAR = ["lin_" + c for c in COLUMNS[1:17]]


def cli_csv(*args):
    status, out, err = run_cli(*args, "--csv", "-")
    assert status == 0, err
    rows = list(csv.reader(io.StringIO(out)))
    return rows[0], [[float(v) for v in row] for row in rows[1:]]


def assert_frame_is_csv(frame, header, rows):
    """The frame has the CSV's columns in its order and, formatted as the CSV prints a number
    (%.10g, zero without a sign), each value reads back as the printed one: the same library
    call made the same doubles, so the only difference allowed is the CSV's rounding."""
    assert list(frame.columns) == header
    assert len(frame) == len(rows)
    for k, row in enumerate(rows):
        for name, expected in zip(header, row):
            v = float(frame[name].iloc[k])
            assert float("%.10g" % (0.0 if v == 0 else v)) == expected, (name, k, v, expected)


# (file, method, keywords in SI, the command line's arguments)
PULSES = [
    ("b747-cruise.yaml", "step", dict(input="elevator", amplitude=math.radians(1), duration=20),
     ["step", "--input", "elevator", "--amplitude", "1", "--duration", "20"]),
    ("navion.yaml", "impulse",
     dict(input="rudder", amplitude=math.radians(2), width=0.5, duration=10, start=1, rate=20),
     ["impulse", "--input", "rudder", "--amplitude", "2", "--width", "0.5", "--duration",
      "10", "--start", "1", "--rate", "20"]),
    ("cessna172.yaml", "doublet", dict(input="aileron", amplitude=math.radians(3), duration=8),
     ["doublet", "--input", "aileron", "--amplitude", "3", "--duration", "8"]),
    ("navion.yaml", "step", dict(input="throttle", amplitude=0.1, duration=15, rtol=1e-10,
                                 atol=1e-10, wind=[5, -2, 0]),
     ["step", "--input", "throttle", "--amplitude", "0.1", "--duration", "15", "--rtol",
      "1e-10", "--atol", "1e-10", "--wind", "5,-2,0"]),
]
MODELS = [("nonlinear", []), ("linear", ["--linear"]), ("compare", ["--compare"])]


@pytest.mark.parametrize("model,flags", MODELS, ids=[m[0] for m in MODELS])
@pytest.mark.parametrize("name,method,keywords,args", PULSES,
                         ids=[f"{p[0]}-{p[1]}-{p[2]['input']}" for p in PULSES])
def test_a_pulse_response_is_the_csv(name, method, keywords, args, model, flags):
    op = flightsim.load(DATA / name).trim()
    frame = getattr(op, method)(model=model, **keywords)
    header, rows = cli_csv(args[0], DATA / name, *args[1:], *flags)
    assert header == COLUMNS + (LINEAR if model == "compare" else [])
    assert_frame_is_csv(frame, header, rows)
    assert frame.attrs["model"] == model
    assert set(frame.attrs["stats"]) == ({"nonlinear", "linear"} if model == "compare"
                                         else {model})


OUTPUTS = ["nz", "nz_sensor", "gamma", "ay"]


@pytest.mark.parametrize("model,flags", MODELS, ids=[m[0] for m in MODELS])
@pytest.mark.parametrize("name,method,keywords,args", PULSES[:3],
                         ids=[f"{p[0]}-{p[1]}-{p[2]['input']}" for p in PULSES[:3]])
def test_the_output_signals_are_the_csv_of_outputs(name, method, keywords, args, model, flags):
    op = flightsim.load(DATA / name).trim()
    frame = getattr(op, method)(model=model, outputs=True, sensor_x=2.5, **keywords)
    header, rows = cli_csv(args[0], DATA / name, *args[1:], *flags, "--outputs", "--sensor-x",
                           "2.5")
    compare = model == "compare"
    assert header == (COLUMNS + (LINEAR if compare else []) + OUTPUTS
                      + (["lin_" + c for c in OUTPUTS] if compare else []))
    assert_frame_is_csv(frame, header, rows)


def test_the_outputs_of_an_input_history_and_their_errors(tmp_path, derivatives_file):
    import pandas as pd

    path = DATA / "cessna172.yaml"
    history = pd.DataFrame({"t": [0, 1, 1.5, 3], "elevator": [0, -0.02, -0.02, 0],
                            "wind_z": [0, 0, 1, 1]})
    file = tmp_path / "inputs.csv"
    history.to_csv(file, index=False)
    header, rows = cli_csv("sim", path, "--inputs", file, "--outputs")
    op = flightsim.load(path).trim()
    frame = op.simulate(history, outputs=True)
    assert_frame_is_csv(frame, header, rows)
    # nz in g at t = 0, the trimmed level flight: the specific force g up, cos(theta) g along
    # the body's -z (to the trim's residual: 1e-9 g is far above it and far below the
    # 1.7e-5 by which cos(theta) differs from 1 here).
    assert frame["nz"].iloc[0] == pytest.approx(math.cos(frame["theta"].iloc[0]), abs=1e-9)
    with pytest.raises(flightsim.InputError, match="^sensor_x: places the nz_sensor column"):
        op.simulate(history, sensor_x=1.0)
    with pytest.raises(flightsim.InputError, match="^outputs: .* the output signals need the "
                                                   "nonlinear model"):
        flightsim.load(derivatives_file).reference().step("elevator", 0.01, outputs=True)


def test_a_derivatives_file_runs_the_linear_model_from_its_reference(derivatives_file):
    op = flightsim.load(derivatives_file).reference()
    frame = op.step("elevator", math.radians(1), duration=20)
    header, rows = cli_csv("step", derivatives_file, "--input", "elevator", "--amplitude", "1",
                           "--duration", "20", "--linear")
    assert frame.attrs["model"] == "linear"
    assert_frame_is_csv(frame, header, rows)
    with pytest.raises(flightsim.InputError, match=r"model='compare' needs an `aerodynamics`"):
        op.step("elevator", 0.01, model="compare")


def test_an_input_history_as_a_frame_or_a_file_is_sim(tmp_path):
    import pandas as pd

    path = DATA / "b747-cruise.yaml"
    history = pd.DataFrame({"t": [0, 1, 1.01, 4, 6], "elevator": [0, 0, -0.01, -0.01, 0],
                            "rudder": [0, 0.005, 0.005, 0, 0],
                            "wind_z": [0, 0, 0, 2, 2]})
    file = tmp_path / "inputs.csv"
    history.to_csv(file, index=False)
    header, rows = cli_csv("sim", path, "--inputs", file)
    op = flightsim.load(path).trim()
    assert_frame_is_csv(op.simulate(history), header, rows)  # duration: the last row's 6 s
    assert_frame_is_csv(op.simulate(file), header, rows)
    assert_frame_is_csv(op.simulate(history.to_dict("list")), header, rows)


def test_a_run_that_leaves_the_model_raises_with_the_command_lines_message():
    path = DATA / "navion.yaml"
    status, _, err = run_cli("step", path, "--altitude", "100", "--input", "elevator",
                             "--amplitude", "3", "--csv", "-")
    assert status == 2
    op = flightsim.load(path).trim(altitude=100)
    with pytest.raises(flightsim.NoSolutionError) as caught:
        op.step("elevator", math.radians(3))
    assert f"flightsim: {caught.value}\n" == err
    # The frame up to the stop travels with the error: its last sample is at the crossing.
    assert caught.value.response["altitude"].iloc[-1] == pytest.approx(0, abs=1e-6)
    assert caught.value.response["t"].iloc[-1] == pytest.approx(6.793, abs=5e-4)


def test_the_method_is_the_command_lines():
    """method= runs what --method runs: the same CSV, and the stats name the method."""
    op = flightsim.load(DATA / "b747-cruise.yaml").trim()
    for method, ran in (("auto", "adams"), ("bdf", "bdf"), ("adams", "adams")):
        frame = op.step("elevator", math.radians(1), duration=20, method=method)
        header, rows = cli_csv("step", DATA / "b747-cruise.yaml", "--input", "elevator",
                               "--amplitude", "1", "--duration", "20", "--method", method)
        assert_frame_is_csv(frame, header, rows)
        stats = frame.attrs["stats"]["nonlinear"]
        assert stats["method"] == ran
        assert (stats["stiffness_ratio"] > 0) == (method == "auto")


@pytest.mark.parametrize("call,message", [
    (lambda op: op.step("flaps", 0.01), "input: unknown control 'flaps'"),
    (lambda op: op.step("elevator", 0.01, model="both"), "model: must be 'nonlinear'"),
    (lambda op: op.step("elevator", 0.01, duration=-1), "duration must be > 0 s"),
    (lambda op: op.step("elevator", 0.01, wind=[200, 0, 0]), "wind: must be finite and at most"),
    (lambda op: op.step("elevator", float("nan")), "amplitude: must be finite"),
    (lambda op: op.step("elevator", 1.0), "elevator: trim"),  # past the control limit
    (lambda op: op.simulate({"t": [0, 2, 1], "elevator": [0, 0, 0]}), "inputs:4"),
    (lambda op: op.step("elevator", 0.01, method="rk4"),
     "IntegratorOptions::method must be auto, adams or bdf, got 'rk4'"),
])
def test_bad_arguments_are_input_errors(call, message):
    op = flightsim.load(DATA / "b747-cruise.yaml").trim()
    with pytest.raises(flightsim.InputError, match=message):
        call(op)


def test_a_response_outlives_every_python_reference_to_its_aircraft():
    # Regression: the operating point alone must keep the C++ aircraft alive (the facade's
    # model kind holds `const Aircraft&`): the Aircraft object and the load's tuple are gone
    # before the run, and runs on four threads at once (the GIL released) agree.
    op = flightsim.load(DATA / "b747-cruise.yaml").trim()
    gc.collect()
    first = op.step("elevator", 0.01, duration=5)
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        frames = list(pool.map(
            lambda _: flightsim.load(DATA / "b747-cruise.yaml").trim().step(
                "elevator", 0.01, duration=5), range(4)))
    for frame in frames:
        assert frame.equals(first)


def test_no_compiled_call_takes_an_eigen_argument():
    # Regression of the crash in a response with `wind` (a call to address 0 inside the
    # module): Debian's pybind11 2.10 loads an Eigen argument through NumPy's PyArray_CopyInto,
    # which NumPy 2 removed from its C-API table. pybind11 names an Eigen parameter
    # numpy.ndarray[...] in the signature it writes into the docstring; none may have one.
    from flightsim import _flightsim

    calls = [f for f in vars(_flightsim).values() if callable(f) and f.__doc__]
    calls += [m for c in (_flightsim.Aircraft, _flightsim.OperatingPoint)
              for m in vars(c).values() if callable(m) and m.__doc__]
    assert len(calls) >= 8
    for f in calls:
        for line in f.__doc__.splitlines():
            if "->" in line:
                assert "numpy.ndarray" not in line.split("->")[0], line
