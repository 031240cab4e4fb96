"""Numbers at the edges of every numeric keyword (issue 27 item 7): +-1e308, 5e-324 and -0.0
give an answer or an InputError naming the keyword, never another error nor a message naming a
C++ function; a string where a number goes is refused; a bad history for simulate() is an
InputError saying what is wrong."""

import math
import re

import pytest

import flightsim
from conftest import DATA

B747 = DATA / "b747-cruise.yaml"
EDGES = (1e308, -1e308, 5e-324, -0.0)


@pytest.fixture(scope="module")
def aircraft():
    return flightsim.load(B747)


@pytest.fixture(scope="module")
def point(aircraft):
    return aircraft.trim()


# Every public call with numeric keywords: (name, call(aircraft, point, **keyword), keywords).
# A keyword's value is the edge; the call's other arguments are a good request.
LOOP = dict(input="elevator", output="theta", kp=-2.0, ki=-0.5, kd=-1.0)
CALLS = [
    ("trim", lambda ac, op, **k: ac.trim(**k),
     ("altitude", "speed", "mach", "gamma", "turn_rate", "bank", "sideslip", "load_factor",
      "throttle", "mass", "cg")),
    ("linearize", lambda ac, op, **k: op.linearize(**k), ("sensor_x",)),
    ("frequency_response", lambda ac, op, **k: op.frequency_response(**k),
     ("wmin", "wmax", "points")),
    ("loop", lambda ac, op, **k: op.loop(**{**LOOP, **k}),
     ("kp", "ki", "kd", "reference", "derivative_filter", "sensor_gain", "sensor_lag", "washout",
      "actuator_lag", "sign", "sensor_x")),
    ("loop disturbance", lambda ac, op, **k: op.loop(**{**LOOP, "disturbance": "gust", **k}),
     ("disturbance_amplitude",)),
    ("root_locus", lambda ac, op, **k: op.root_locus(**{"min_gain": 0.0, "max_gain": 2.0,
                                                        "points": 3, **LOOP, **k}),
     ("min_gain", "max_gain", "points")),
    ("step", lambda ac, op, **k: op.step(**{"input": "elevator", "amplitude": 0.01,
                                            "duration": 2.0, **k}),
     ("amplitude", "duration", "start", "rate", "rtol", "atol", "sensor_x")),
    ("impulse", lambda ac, op, **k: op.impulse(**{"input": "elevator", "amplitude": 0.01,
                                                  "duration": 2.0, **k}),
     ("width",)),
    ("doublet", lambda ac, op, **k: op.doublet(**{"input": "elevator", "amplitude": 0.01,
                                                  "duration": 2.0, **k}),
     ("width",)),
    ("simulate", lambda ac, op, **k: op.simulate({"t": [0.0, 1.0], "elevator": [0.0, 0.01]},
                                                 **{"duration": 2.0, **k}),
     ("duration",)),
    ("sweep", lambda ac, op, **k: flightsim.sweep(B747, **k),
     ("altitude", "speed", "mach", "mass", "cg", "throttle")),
]
CASES = [(name, call, keyword, value) for name, call, keywords in CALLS
         for keyword in keywords for value in EDGES]

# Keywords that need another to mean anything (sensor_x places nz_sensor of outputs=True).
NEEDS = {("step", "sensor_x"): {"outputs": True}}

# Where the message names the quantity the keyword sets rather than the keyword: the condition's
# limits are in Mach and speed whichever was given ("Mach 3.4e+305 is past 0.95" for speed=1e308,
# "speed 1.46e-321 m/s is below 1 m/s" for mach=5e-324), and a pulse's amplitude is checked as
# the control it moves ("elevator: trim ... plus the input reaches inf deg ... beyond its limit"),
# as is an impulse's height amplitude / width (inf for width=5e-324).
ALIASES = {"speed": r"speed|Mach", "mach": r"mach|Mach|speed", "amplitude": r"amplitude|elevator",
           "width": r"width|elevator"}


def _finite(value):
    """Whether every number in a result (dicts, lists, frames, arrays) is finite or None."""
    import numpy as np
    import pandas as pd

    if isinstance(value, pd.DataFrame):
        return bool(np.isfinite(value.to_numpy(dtype=float)).all())
    if isinstance(value, dict):
        return all(_finite(v) for v in value.values())
    if isinstance(value, (list, tuple)):
        return all(_finite(v) for v in value)
    if isinstance(value, np.ndarray) and value.dtype.kind in "fc":
        return bool(np.isfinite(value).all())
    if isinstance(value, (float, complex)):
        return math.isfinite(abs(value))
    return True


@pytest.mark.parametrize("name,call,keyword,value", CASES,
                         ids=[f"{c[0]}-{c[2]}={c[3]!r}" for c in CASES])
def test_an_edge_number_is_an_answer_or_an_input_error_naming_the_keyword(
        aircraft, point, name, call, keyword, value):
    extra = NEEDS.get((name, keyword), {})
    try:
        result = call(aircraft, point, **{keyword: value}, **extra)
    except flightsim.InputError as e:
        message = str(e)
        words = ALIASES.get(keyword, keyword)
        assert re.search(rf"\b({words})\b", message), f"{name}({keyword}={value!r}): {message}"
        assert "::" not in message and "--" not in message, message
        assert not re.search(r"\b[A-Z][A-Za-z]+\(", message), message  # no C++ function
        return
    except flightsim.NoSolutionError as e:
        # A well-posed request without a solution (no trim at that condition) is an answer.
        assert "::" not in str(e), str(e)
        return
    assert _finite(result) if name != "sweep" else True, f"{name}({keyword}={value!r})"


@pytest.mark.parametrize("call,keyword", [
    (lambda: flightsim.sweep(B747, altitude="100"), "altitude"),
    (lambda: flightsim.sweep(B747, speed="230"), "speed"),
    (lambda: flightsim.sweep(B747, mass="300000"), "mass"),
    (lambda: flightsim.load(B747).trim(altitude="100"), "altitude"),
    (lambda: flightsim.load(B747).trim().loop(output="theta", kp="1"), "kp"),
    (lambda: flightsim.load(B747).trim().step("elevator", "0.01", duration=1.0), "amplitude"),
])
def test_a_string_where_a_number_goes_is_refused(call, keyword):
    with pytest.raises(flightsim.InputError, match=rf"\b{keyword}\b.*number"):
        call()


@pytest.mark.parametrize("columns,words", [
    ({"t": [0.0, 1.0], "elevator": [0.0, math.nan]}, r"elevator.*not a finite number"),
    ({"t": [0.0, 1.0], "elevator": [0.0]}, r"columns.*same length|length"),
    ({"t": [0.0, 1.0], "elevator": [0.0, None]}, r"elevator"),
    ({"t": [0.0, 1.0], "elevator": [b"0", b"1"]}, r"elevator"),
    ({"t": [0.0, 1.0], "elevator": None}, r"elevator"),
    ({"t": [0.0, 1.0], "elevator": b"01"}, r"elevator"),
    ({"t": [0.0, 1.0], "elevator": "01"}, r"elevator"),
])
def test_a_bad_history_is_an_input_error_saying_which(point, columns, words):
    with pytest.raises(flightsim.InputError, match=words):
        point.simulate(columns, duration=1.0)
