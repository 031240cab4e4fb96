"""Loops on every signal `loop --output` takes (the output signals nz, nz_sensor, altitude,
gamma, ay among them), the regulator view (`--disturbance`) and the root locus (`--locus`):
each equal to the command line's `loop --json`."""

import math

import numpy as np
import pytest

import flightsim
from conftest import DATA, assert_json_equal, cli_json, printed

B747 = DATA / "b747-cruise.yaml"
# Every signal `loop --output` takes (docs/cli/loop.md), with a control of its block.
SIGNALS = ([("elevator", s) for s in ("u", "w", "q", "theta", "alpha", "V", "nz", "nz_sensor",
                                       "altitude", "gamma")]
           + [("aileron", s) for s in ("v", "p", "r", "phi", "psi", "beta", "ay")])


def re_im(values):
    return [{"re": z.real, "im": z.imag} for z in values]


def as_json(loop):
    """A loop's dict in the form of `loop --json` (poles as {re, im} with their modes)."""
    loop = dict(loop)
    loop.pop("open_loop_system")
    closed = dict(loop["closed_loop"])
    poles = [dict(p, mode=m) for p, m in zip(re_im(closed.pop("poles")), closed.pop("modes"))]
    return dict(loop, open_loop=dict(loop["open_loop"], poles=re_im(loop["open_loop"]["poles"])),
                closed_loop=dict(poles=poles, **closed))


@pytest.fixture(scope="module")
def cruise():
    return flightsim.load(B747).trim()


@pytest.mark.parametrize("control,output", SIGNALS, ids=[s for _, s in SIGNALS])
def test_a_loop_on_every_signal_is_loop_json(cruise, control, output):
    # nz_sensor 10 m ahead of the centre of mass (the 747's cockpit is ~25 m ahead).
    sensor = ["--sensor-x", "10"] if output == "nz_sensor" else []
    expected = cli_json("loop", B747, "--input", control, "--output", output, "--pid",
                        "-0.1,0,0", "--actuator-lag", "0.1", *sensor)
    loop = cruise.loop(control, output, kp=-0.1, actuator_lag=0.1,
                       sensor_x=10.0 if sensor else None,
                       # the command line's --reference 1: deg for an angle or a rate, else SI
                       reference=math.radians(1) if expected["closed_loop"]["step"]["reference"]
                       != 1 else 1.0)
    assert_json_equal(as_json(loop), expected)


def test_an_nz_sensor_loop_moves_with_the_sensor_and_sensor_x_needs_nz_sensor(cruise):
    at_cg = cruise.loop("elevator", "nz_sensor", kp=-0.1)
    ahead = cruise.loop("elevator", "nz_sensor", kp=-0.1, sensor_x=10.0)
    # At the centre of mass nz_sensor is nz; 10 m ahead the pitch acceleration adds to it.
    assert at_cg["closed_loop"]["poles"] == cruise.loop("elevator", "nz", kp=-0.1)[
        "closed_loop"]["poles"]
    assert ahead["closed_loop"]["poles"] != at_cg["closed_loop"]["poles"]
    with pytest.raises(flightsim.InputError, match="^sensor_x: places the nz_sensor output"):
        cruise.loop("elevator", "nz", kp=-0.1, sensor_x=10.0)
    reference = flightsim.load(DATA / "b747-derivatives.yaml").reference()
    with pytest.raises(flightsim.InputError, match="^output/measure: .* need the nonlinear model"):
        reference.loop("elevator", "nz", kp=-0.1)


# (keywords of op.loop, the command line's flags): the docs' yaw damper as a regulator against
# a side gust; a sensor bias on a pitch-attitude hold; an input disturbance (a 1 deg elevator
# offset) on a normal-load-factor loop.
REGULATORS = [
    (dict(input="rudder", output="r", kp=-2, washout=3, actuator_lag=0.1, disturbance="gust"),
     ["--input", "rudder", "--output", "r", "--pid", "-2,0,0", "--washout", "3",
      "--actuator-lag", "0.1", "--disturbance", "gust"]),
    (dict(input="elevator", output="theta", kp=-2, ki=-0.5, kd=-1, actuator_lag=0.1,
          disturbance="noise", disturbance_amplitude=math.radians(0.5)),
     ["--input", "elevator", "--output", "theta", "--pid", "-2,-0.5,-1", "--actuator-lag",
      "0.1", "--disturbance", "noise", "--disturbance-amplitude", "0.5"]),
    (dict(input="elevator", output="nz", kp=-0.5, actuator_lag=0.1,
          disturbance="input", disturbance_amplitude=math.radians(1)),
     ["--input", "elevator", "--output", "nz", "--pid", "-0.5,0,0", "--actuator-lag", "0.1",
      "--disturbance", "input"]),
]


@pytest.mark.parametrize("keywords,flags", REGULATORS, ids=[k["disturbance"]
                                                              for k, _ in REGULATORS])
def test_the_regulator_view_is_loop_json(cruise, keywords, flags):
    expected = cli_json("loop", B747, *flags)
    loop = cruise.loop(**keywords)
    disturbance = expected["closed_loop"]["disturbance"]
    # The command line gives the amplitude in its display unit (deg) and names it; Python's
    # is SI, as given: the same number in rad.
    assert disturbance.pop("unit") in ("m/s", "deg")
    if keywords["disturbance"] != "gust":
        disturbance["amplitude"] = printed(math.radians(disturbance["amplitude"]))
    if keywords["disturbance"] == "noise":  # no open-loop response to a sensor bias
        assert all(v is None for v in disturbance["open_loop"].values())
    actual = as_json(loop)
    assert "step" not in actual["closed_loop"]
    assert_json_equal(actual, expected)
    assert loop["closed_loop"]["disturbance"]["peak"] is not None


def test_a_gust_on_a_plant_without_one_is_an_input_error(cruise):
    # The plant of an output signal is the block of its C and D rows, without a gust input.
    with pytest.raises(flightsim.InputError, match="^disturbance: the plant nz -> elevator has "
                                                   "no gust input"):
        cruise.loop("elevator", "nz", kp=-0.5, disturbance="gust")
    with pytest.raises(flightsim.InputError, match="^disturbance: must be"):
        cruise.loop("elevator", "theta", kp=-1, disturbance="wind")
    with pytest.raises(flightsim.InputError, match="^disturbance_amplitude"):
        cruise.loop("elevator", "theta", kp=-1, disturbance="input", disturbance_amplitude=0)


LOCI = [
    (dict(input="elevator", output="theta", kp=-2, ki=-0.5, kd=-1, actuator_lag=0.1),
     ["--input", "elevator", "--output", "theta", "--pid", "-2,-0.5,-1", "--actuator-lag",
      "0.1"], (0.0, 100.0, 11)),
    (dict(input="elevator", output="nz_sensor", kp=-0.5, actuator_lag=0.1, sensor_x=10.0),
     ["--input", "elevator", "--output", "nz_sensor", "--sensor-x", "10", "--pid", "-0.5,0,0",
      "--actuator-lag", "0.1"], (0.0, 40.0, 21)),
]


@pytest.mark.parametrize("keywords,flags,gains", LOCI, ids=[k["output"] for k, _, _ in LOCI])
def test_the_root_locus_is_loop_locus_json_and_eig_at_its_gains(cruise, keywords, flags, gains):
    kmin, kmax, n = gains
    expected = cli_json("loop", B747, *flags, "--locus", f"{kmin:g}:{kmax:g}:{n}")
    locus = cruise.root_locus(kmin, kmax, n, **keywords)
    branches = locus["locus"]["branches"]
    actual = dict(locus, locus=dict(gains=list(locus["locus"]["gains"]),
                                    branches=[dict(b, poles=re_im(b["poles"]))
                                              for b in branches]))
    assert_json_equal(actual, expected)
    # At the sixth gain k the branches are the closed-loop poles of the design with its PID
    # gains times k (only k J enters 1 + k L0 = 0), op.loop computed independently of the
    # locus: to 1e-9 of the spectrum's scale, the two closed-loop matrices (k on the plant's
    # input, or in J) being different roundings of one system.
    k = locus["locus"]["gains"][5]
    scaled = dict(keywords, **{g: k * keywords.get(g, 0.0) for g in ("kp", "ki", "kd")})
    design = np.sort_complex(np.array(cruise.loop(**scaled)["closed_loop"]["poles"]))
    at_k = np.sort_complex(np.array([b["poles"][5] for b in branches]))
    scale = max(1.0, np.max(np.abs(design)))
    assert np.max(np.abs(at_k - design)) <= 1e-9 * scale


def test_bad_root_locus_gains_are_input_errors(cruise):
    with pytest.raises(flightsim.InputError, match="^min_gain, max_gain: needs min_gain"):
        cruise.root_locus(1.0, 0.0, input="elevator", output="theta", kp=-1)
    with pytest.raises(flightsim.InputError, match="^points: must be 2 to"):
        cruise.root_locus(0.0, 1.0, 1, input="elevator", output="theta", kp=-1)
