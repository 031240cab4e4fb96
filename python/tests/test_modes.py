"""OperatingPoint.modes against `flightsim modes --json`, and the poles of to_control()."""

import os

import numpy as np
import pytest

import flightsim
from conftest import assert_json_equal, cli_json


def analyses(path):
    """(the Python modes, the CLI's modes JSON) of a file, trimmed or at its reference."""
    return flightsim.load(path).operating_point().modes(), cli_json("modes", path)


def check_against_cli(modes, expected):
    blocks = ("longitudinal", "lateral")
    assert [m.name for m in modes] == [m["name"] for b in blocks for m in expected[b]["modes"]]
    i = 0
    for block in blocks:
        for m in expected[block]["modes"]:
            mode = modes[i]
            i += 1
            assert mode.block == block
            assert_json_equal(mode.as_dict(), m, f"{block}.{m['name']}")
            # The complex eigenvector is the JSON's magnitude and phase.
            for c in m["eigenvector"]:
                z = mode.eigenvector[c["state"]]
                assert abs(z) == pytest.approx(c["magnitude"], rel=1e-11, abs=1e-15)
            approximations = [a for a in expected[block]["approximations"]
                              if a["mode"] == m["name"]]
            assert len(mode.approximations) == len(approximations)
            for a, e in zip(mode.approximations, approximations):
                mine = dict(a, eigenvalue={"re": a["eigenvalue"].real,
                                           "im": a["eigenvalue"].imag})
                assert_json_equal({k: mine[k] for k in e}, e)
    # Every verdict of the file's flying qualities lands on exactly one mode.
    hq = expected.get("handling_qualities")
    verdicts = [v for mode in modes for v in mode.verdicts]
    assert len(verdicts) == (len(hq["verdicts"]) if hq else 0)
    if hq:
        by_criterion = {v["criterion"]: v for v in verdicts}
        for e in hq["verdicts"]:
            assert_json_equal(by_criterion[e["criterion"]], e)
        for mode in modes:
            levels = [v["level"] for v in mode.verdicts if v["level"] is not None]
            assert mode.level == (max(levels) if levels else None)


def test_modes_equal_the_cli_json(build_up_file):
    check_against_cli(*analyses(build_up_file))


def test_modes_of_a_derivatives_file_equal_the_cli_json(derivatives_file):
    modes, expected = analyses(derivatives_file)
    assert {m.name for m in modes} == {"short_period", "phugoid", "roll", "spiral", "dutch_roll"}
    check_against_cli(modes, expected)


def test_asymmetric_aircraft_modes_carry_the_coupled_roots():
    """JSBSim's c172x (its propeller makes it asymmetric): the same modes as the CLI, each
    with the coupled model's root; a symmetric file's modes have none."""
    jsbsim = pytest.importorskip("jsbsim")
    path = os.path.join(jsbsim.get_default_root_dir(), "aircraft", "c172x", "c172x.xml")
    modes = flightsim.load(path).trim(altitude=1524.0, speed=50.0).modes()
    expected = cli_json("modes", path, "--altitude", "1524", "--speed", "50")
    assert expected["coupling"] > 0
    check_against_cli(modes, expected)
    assert all(isinstance(m.coupled_eigenvalue, complex) for m in modes)


def test_symmetric_aircraft_modes_have_no_coupled_roots(build_up_file):
    assert all(m.coupled_eigenvalue is None
               for m in flightsim.load(build_up_file).operating_point().modes())


def test_body_axes_give_the_same_eigenvalues_as_the_cli(build_up_file):
    modes = flightsim.load(build_up_file).trim().modes(axes="body")
    expected = cli_json("modes", build_up_file, "--axes", "body")
    check_against_cli(modes, expected)


def roots(modes, block):
    """The block's roots from its modes: each complex pair with its conjugate."""
    out = []
    for m in modes:
        if m.block == block:
            out.append(m.eigenvalue)
            if m.eigenvalue.imag != 0:
                out.append(m.eigenvalue.conjugate())
    return np.array(out)


@pytest.mark.parametrize("use_reference", [False, True])
def test_poles_of_to_control_are_the_eigenvalues_of_the_modes(build_up_file, derivatives_file,
                                                              use_reference):
    path = derivatives_file if use_reference else build_up_file
    op = flightsim.load(path).operating_point()
    model, modes = op.linearize(), op.modes()
    # Longitudinal: four roots. Lateral: the four of the modes and psi's free integrator at 0.
    for block, extra in (("longitudinal", []), ("lateral", [0.0])):
        poles = np.sort_complex(getattr(model, block).to_control().poles())
        expected = np.sort_complex(np.concatenate([roots(modes, block), extra]))
        assert len(poles) == len(expected)
        scale = np.abs(expected).max()
        for p, e in zip(poles, expected):
            # 1e-9 relative: two eigen-solvers (Eigen's, LAPACK's through NumPy) on the same
            # well-conditioned 4x4 or 5x5 agree to ~1e-13; the root at 0 against the block's
            # largest root.
            assert abs(p - e) <= 1e-9 * (abs(e) if e != 0 else scale), (block, p, e)
