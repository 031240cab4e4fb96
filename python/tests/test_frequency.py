"""Derivatives, transfer functions, frequency responses and loops: equal to the command line's
JSON (`derivs`, `tf`, `freq`, `loop`), and checked against python-control computing the same
from the `ss` object of op.linearize() (an independent computation)."""

import math

import numpy as np
import pytest

import flightsim
from conftest import DATA, DERIVATIVES_FILE, assert_json_equal, cli_json

FILES = ["b747-cruise.yaml", "navion.yaml", DERIVATIVES_FILE]
# (input, output) pairs of one block each, outputs that are states of to_control()'s system.
PAIRS = [("elevator", "theta"), ("elevator", "q"), ("throttle", "u"), ("aileron", "phi"),
         ("rudder", "r")]


def re_im(values):
    return [{"re": z.real, "im": z.imag} for z in values]


def point(name):
    return flightsim.load(DATA / name).operating_point()


@pytest.mark.parametrize("name", FILES)
def test_derivatives_are_derivs_json(name):
    expected = cli_json("derivs", DATA / name)
    actual = point(name).derivatives()
    assert_json_equal(actual, {k: expected[k] for k in ("reference", "nondimensional",
                                                        "dimensional")})


@pytest.mark.parametrize("name", FILES)
@pytest.mark.parametrize("control,output", PAIRS)
def test_a_transfer_function_is_tf_json_and_python_controls(name, control, output):
    op = point(name)
    expected = cli_json("tf", DATA / name, "--input", control, "--output", output)
    d = op.transfer_function(control, output, as_dict=True)
    assert_json_equal(dict(d, poles=re_im(d["poles"]), zeros=re_im(d["zeros"])), expected)

    import control as ct

    tf = op.transfer_function(control, output)
    assert tf.input_labels == [control] and tf.output_labels == [output]
    # python-control's own transfer function of the same block of the ss object (ss2tf),
    # compared as G(i w) over the frequencies that matter (0.01..10 rad/s: phugoid to short
    # period and roll): flightsim's polynomials come from its Hessenberg realization, control's
    # from another factorization of the same A, B, C, D, so they differ by rounding amplified
    # by the conditioning of the lightly damped phugoid and Dutch roll: largest measured 4e-12
    # of the largest |G| on the grid; 1e-9 is 250 times that.
    model = op.linearize()
    block = model.longitudinal if control in model.longitudinal.inputs else model.lateral
    sys = block.to_control()[output, control]
    theirs = ct.ss2tf(sys)
    s = 1j * np.logspace(-2, 1, 61)
    mine, other = tf(s), theirs(s)
    assert np.max(np.abs(mine - other)) <= 1e-9 * np.max(np.abs(other))


@pytest.mark.parametrize("name", FILES)
@pytest.mark.parametrize("control,output", PAIRS[:1] + PAIRS[3:])
def test_a_frequency_response_is_freq_json_and_python_controls(name, control, output):
    op = point(name)
    expected = cli_json("freq", DATA / name, "--input", control, "--output", output,
                        "--wmin", "0.01", "--wmax", "50", "--points", "120")
    frame = op.frequency_response(control, output, wmin=0.01, wmax=50, points=120)
    assert list(frame.columns) == ["frequency", "magnitude_db", "phase_deg"]
    actual = {"input": control, "output": output}
    actual.update({k: list(frame[k]) for k in frame.columns})
    actual.update({k: frame.attrs[k] for k in ("gain_crossovers", "resonances", "bandwidth")})
    assert_json_equal(actual, expected)

    import control as ct

    # python-control's frequency response of the ss block, an evaluation of C (iwI - A)^-1 B + D
    # by its own solver: the same complex number as 10^(dB/20) e^(i phase), largest relative
    # difference measured 7e-14 (the dB and degree conversions); 1e-11 is 140 times that.
    model = op.linearize()
    block = model.longitudinal if control in model.longitudinal.inputs else model.lateral
    response = ct.frequency_response(block.to_control()[output, control], frame["frequency"])
    theirs = np.asarray(response.complex).ravel()
    mine = 10 ** (frame["magnitude_db"] / 20) * np.exp(1j * np.radians(frame["phase_deg"]))
    assert np.max(np.abs(mine - theirs) / np.abs(theirs)) <= 1e-11


LOOPS = [  # (file, input, output, kp, ki, kd, actuator lag), as docs/cli/loop.md's examples
    ("b747-cruise.yaml", "elevator", "theta", -2, -0.5, -1, 0.1),
    ("b747-cruise.yaml", "aileron", "phi", -2, 0, -1, 0.1),
    ("navion.yaml", "elevator", "q", -0.5, 0, 0, 0.05),
]


@pytest.mark.parametrize("name,control,output,kp,ki,kd,lag", LOOPS,
                         ids=[f"{c[0]}-{c[1]}-{c[2]}" for c in LOOPS])
def test_a_loop_is_loop_json_and_python_controls_margins(name, control, output, kp, ki, kd,
                                                         lag):
    op = point(name)
    expected = cli_json("loop", DATA / name, "--input", control, "--output", output, "--pid",
                        f"{kp},{ki},{kd}", "--actuator-lag", lag)
    loop = op.loop(control, output, kp=kp, ki=ki, kd=kd, actuator_lag=lag,
                   reference=math.radians(1))  # the command line's --reference 1 (deg)
    L = loop.pop("open_loop_system")
    closed = dict(loop["closed_loop"])
    poles = [dict(p, mode=m) for p, m in zip(re_im(closed.pop("poles")), closed.pop("modes"))]
    actual = dict(loop, open_loop=dict(loop["open_loop"], poles=re_im(loop["open_loop"]["poles"])),
                  closed_loop=dict(poles=poles, **closed))
    assert_json_equal(actual, expected)

    import control as ct

    # The same loop built by python-control from the body-axes ss object (the axes the
    # sensors measure in): plant F, PID with flightsim's derivative filter (0.01 s), actuator
    # lag; negative feedback, so L = J A F and the closed loop is feedback(L, 1).
    model = op.linearize(axes="body")
    block = model.longitudinal if control in model.longitudinal.inputs else model.lateral
    # psi, which nothing depends on (its column of A is zero), left out as flightsim's plant
    # leaves out the states its signal does not see: else feedback() keeps its pole at 0.
    keep = [i for i, state in enumerate(block.states) if state != "psi"]
    assert "psi" not in block.states or not block.A[:, block.states.index("psi")].any()
    F = ct.ss(block.A[np.ix_(keep, keep)], block.B[keep, block.inputs.index(control)],
              np.eye(len(keep))[[block.states.index(output)]], 0)
    s = ct.tf("s")
    J = kp + ki / s + kd * s / (0.01 * s + 1) if ki else kp + kd * s / (0.01 * s + 1)
    theirs = J * (1 / (lag * s + 1)) * F
    gm, pm, _, w_pc, w_gc, _ = ct.stability_margins(theirs)
    open_loop = loop["open_loop"]
    # python-control finds the crossovers as roots of its own polynomial form of L, flightsim
    # refines them on L(iw) to 1e-10 relative: largest relative difference measured 2.1e-10 (the
    # aileron loop); 1e-8 is 50 times that.
    assert w_gc == pytest.approx(open_loop["gain_crossover"], rel=1e-8)
    assert pm == pytest.approx(open_loop["phase_margin_deg"], rel=1e-8)
    # python-control finds phase crossovers as roots of its polynomial form of L, so where L(iw)
    # has a zero (q = s theta: L(0) = 0) it can report one at w ~ 0 on rounding noise: 296 dB on
    # the Navion's q loop on one machine, none on another. A gain margin past 200 dB (|L| at
    # 1e-10, rounding of these polynomials) or a crossover beyond 1e6 rad/s is that artefact,
    # not a crossing of L(iw); the margins are compared only where the crossover is real. Where
    # flightsim reports no gain margin, L(iw) is also checked, independently of both, not to
    # cross -180 deg over 1e-6 to 1e6 rad/s.
    real_crossover = np.isfinite(gm) and gm < 1e10 and w_pc < 1e6
    if open_loop["gain_margin_db"] is None:
        assert not real_crossover, (gm, w_pc)
        band = np.logspace(-6, 6, 200001)
        phase = np.unwrap(np.angle(theirs(1j * band)))
        turns = (phase + math.pi) / (2 * math.pi)  # an integer where the phase is -180 deg mod 360
        assert not np.any(np.diff(np.floor(turns)) != 0), "L(iw) crosses -180 deg"
    else:
        assert real_crossover
        assert 20 * math.log10(gm) == pytest.approx(open_loop["gain_margin_db"], rel=1e-8)
        assert w_pc == pytest.approx(open_loop["phase_crossover"], rel=1e-8)
    # flightsim's L(s) as a StateSpace is the same function: two realizations of one product,
    # largest difference measured 1.4e-14 of the peak |L|; 1e-11 is 700 times that.
    w = 1j * np.logspace(-2, 2, 41)
    assert np.max(np.abs(L(w) - theirs(w))) <= 1e-11 * np.max(np.abs(theirs(w)))
    # The closed-loop poles: the eigenvalues of python-control's feedback(L, 1), relative to
    # the largest pole (the filter's near 100 rad/s): largest measured 7e-15; 1e-11 allows the
    # rounding of an eigenvalue problem of this size and spread.
    theirs_poles = np.sort_complex(ct.feedback(theirs, 1).poles())
    mine = np.sort_complex(np.array(loop["closed_loop"]["poles"]))
    scale = np.max(np.abs(mine))
    assert len(mine) == len(theirs_poles)
    for p in mine:
        assert np.min(np.abs(theirs_poles - p)) <= 1e-11 * scale, p


def test_a_loop_names_the_measured_signal_once():
    op = point("b747-cruise.yaml")
    with pytest.raises(flightsim.InputError, match="output or measure"):
        op.loop("elevator", kp=-1)
    with pytest.raises(flightsim.InputError, match="output or measure"):
        op.loop("elevator", output="theta", measure={"q": 1}, kp=-1)
    combined = op.loop("elevator", measure={"q": 1, "theta": 0.5}, kp=-1)
    assert combined["closed_loop"]["stable"]


def test_derivative_on_the_measurement_is_the_cli_s_and_keeps_the_poles():
    # The Cessna pitch loop: with the derivative on the measurement only G_yr changes
    # (the poles and margins are those of the loop on the error, to the printed digits).
    op = point("cessna172.yaml")
    flags = ("--input", "elevator", "--output", "theta", "--pid", "-2,-0.5,-0.3")
    on_error = op.loop("elevator", "theta", kp=-2, ki=-0.5, kd=-0.3, reference=math.radians(1))
    loop = op.loop("elevator", "theta", kp=-2, ki=-0.5, kd=-0.3, reference=math.radians(1),
                   derivative_on="measurement")
    expected = cli_json("loop", DATA / "cessna172.yaml", *flags, "--derivative-on", "measurement")
    assert loop["design"]["derivative_on"] == expected["design"]["derivative_on"] == "measurement"
    assert loop["closed_loop"]["modes"] == [p["mode"] for p in expected["closed_loop"]["poles"]]
    assert loop["closed_loop"]["step"]["rise_time"] == pytest.approx(
        expected["closed_loop"]["step"]["rise_time"], rel=1e-9)
    assert np.allclose(np.sort_complex(loop["closed_loop"]["poles"]),
                       np.sort_complex(on_error["closed_loop"]["poles"]), rtol=1e-12, atol=0)
    assert loop["closed_loop"]["step"]["rise_time"] != on_error["closed_loop"]["step"]["rise_time"]
    with pytest.raises(flightsim.InputError, match="derivative_on"):
        op.loop("elevator", "theta", kp=-2, derivative_on="the error")
