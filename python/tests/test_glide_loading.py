"""Aircraft.trim's glide (glide=, throttle=) and loading (mass=, cg=) against the command line's
--glide, --throttle, --mass and --cg, through trim, modes and linearize --json."""

import csv
import io
import math

import numpy as np
import pytest

import flightsim
from conftest import DATA, assert_json_equal, cli_json, run_cli
from test_modes import check_against_cli

# (file, Python keywords, the same request as flags): glides and loadings.
GLIDES = [
    ("ask21.yaml", {}, []),  # no engines: always a glide
    ("ask21.yaml", {"speed": 30.0}, ["--speed", "30"]),
    ("ask21.yaml", {"glide": True, "altitude": 500.0}, ["--glide", "--altitude", "500"]),
    ("cessna172.yaml", {"glide": True}, ["--glide"]),
    ("cessna172.yaml", {"throttle": 0.2}, ["--throttle", "0.2"]),
    ("navion.yaml", {"glide": True, "throttle": 0.1}, ["--glide", "--throttle", "0.1"]),
]
LOADINGS = [
    ("cessna172.yaml", {"mass": 1460.6}, ["--mass", "1460.6"]),
    ("cessna172.yaml", {"cg": 0.1}, ["--cg", "0.1"]),
    ("cessna172.yaml", {"cg": -0.05}, ["--cg", "-0.05"]),
    ("cessna172.yaml", {"cg": "15%"}, ["--cg", "15%"]),
    ("cessna172.yaml", {"cg": "30%MAC"}, ["--cg", "30%MAC"]),
    ("cessna172.yaml", {"cg": "21.26%"}, ["--cg", "21.26%"]),
    ("navion.yaml", {"mass": 1100.0, "cg": 0.08}, ["--mass", "1100", "--cg", "0.08"]),
    ("b747-cruise.yaml", {"mass": 250000.0, "cg": 0.5}, ["--mass", "250000", "--cg", "0.5"]),
]


def ids(cases):
    return [f"{name}{''.join(flags)}" for name, _, flags in cases]


@pytest.mark.parametrize("name,keywords,flags", GLIDES + LOADINGS, ids=ids(GLIDES + LOADINGS))
def test_trim_equals_the_cli_json(name, keywords, flags):
    expected = cli_json("trim", DATA / name, *flags)
    op = flightsim.load(DATA / name).trim(**keywords)
    assert_json_equal(op.as_dict(), expected["trim"])
    assert_json_equal(op.condition, expected["condition"])
    assert op.gamma == op.condition["gamma"]


@pytest.mark.parametrize("name,keywords,flags", GLIDES, ids=ids(GLIDES))
def test_a_glide_solves_the_flight_path_angle_at_the_fixed_throttle(name, keywords, flags):
    op = flightsim.load(DATA / name).trim(**keywords)
    assert op.glide
    assert op.throttle == keywords.get("throttle", 0.0)
    # Power off (or nearly) the path descends.
    assert op.gamma < 0


def test_a_powered_trim_is_not_a_glide():
    op = flightsim.load(DATA / "cessna172.yaml").trim()
    assert not op.glide and op.gamma == 0.0


@pytest.mark.parametrize("name,keywords,flags", GLIDES[:2] + LOADINGS[:4],
                         ids=ids(GLIDES[:2] + LOADINGS[:4]))
def test_modes_and_linear_model_at_the_glide_or_loading_equal_the_cli_json(name, keywords,
                                                                          flags):
    op = flightsim.load(DATA / name).trim(**keywords)
    check_against_cli(op.modes(), cli_json("modes", DATA / name, *flags))
    expected = cli_json("linearize", DATA / name, *flags)
    model = op.linearize()
    assert_json_equal(model.full.A.tolist(), expected["full"]["A"], "full.A")
    assert_json_equal(model.full.B.tolist(), expected["full"]["B"], "full.B")


@pytest.mark.parametrize("keywords,flags", [
    ({"cg": 2.0}, ["--cg", "2"]),
    ({"mass": 0.001}, ["--mass", "0.001"]),
    ({"glide": True, "gamma": 0.01}, ["--glide", "--gamma", "0.5729577951308232"]),
    ({"throttle": 1.5}, ["--throttle", "1.5"]),
])
def test_bad_glide_or_loading_is_the_cli_message_in_keywords(keywords, flags):
    path = DATA / "cessna172.yaml"
    status, _, err = run_cli("trim", path, *flags)
    assert status == 1
    expected = err.strip().removeprefix("flightsim: ")
    for flag in ("--glide", "--throttle", "--gamma", "--mass", "--cg"):
        expected = expected.replace(flag, flag[2:])
    with pytest.raises(flightsim.InputError) as error:
        flightsim.load(path).trim(**keywords)
    # The command line's value is in degrees for --gamma; the rest of the line is the same.
    assert str(error.value).split(", got")[0] == expected.split(", got")[0]


@pytest.mark.parametrize("cg", ["abc%", "25 %", "%", "1e%MAC", "25%mac%", "nan%", "0.1"])
def test_a_cg_string_that_is_not_a_percentage_is_an_input_error(cg):
    with pytest.raises(flightsim.InputError, match="^cg: '.*' must be a number of metres"):
        flightsim.load(DATA / "cessna172.yaml").trim(cg=cg)


def test_a_percentage_needs_the_files_configuration():
    # The glider has no configuration block: no mean aerodynamic chord position to measure from.
    status, _, err = run_cli("trim", DATA / "ask21.yaml", "--cg", "25%")
    assert status == 1
    with pytest.raises(flightsim.InputError, match="^cg") as error:
        flightsim.load(DATA / "ask21.yaml").trim(cg="25%")
    assert str(error.value) == err.strip().removeprefix("flightsim: ").replace("--cg", "cg")


@pytest.mark.parametrize("name,keywords,flags", [GLIDES[0], LOADINGS[0], LOADINGS[4]],
                         ids=ids([GLIDES[0], LOADINGS[0], LOADINGS[4]]))
def test_a_step_from_the_glide_or_loading_is_the_clis(name, keywords, flags):
    # The operating point carries the loaded aircraft into the time response: the same run on
    # the same grid as the CLI's. 1e-8 of each column's largest magnitude: the CSV's 9
    # significant digits round by at most 5e-9 of a value (1e-12 absolute for the columns that
    # are numerical zeros, ~1e-17). The file's own loading is far off (z at 5 s: 27.6 m against
    # 42.1 m at --cg 30%).
    status, out, err = run_cli("step", DATA / name, *flags, "--input", "elevator",
                               "--amplitude", "1", "--duration", "5", "--csv", "-")
    assert status == 0, err
    rows = list(csv.DictReader(io.StringIO(out)))
    frame = flightsim.load(DATA / name).trim(**keywords).step("elevator", math.radians(1),
                                                                duration=5.0)
    assert len(frame) == len(rows)
    for column in rows[0]:
        expected = np.array([float(r[column]) for r in rows])
        scale = max(np.abs(expected).max(), 1e-300)
        assert np.abs(frame[column].to_numpy() - expected).max() <= 1e-8 * scale + 1e-12, column
