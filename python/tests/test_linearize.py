"""OperatingPoint.linearize against `flightsim linearize --json`, and LinearModel's blocks."""

import numpy as np
import pytest

import flightsim
from conftest import DATA, assert_json_equal, cli_json


def system_dict(s):
    return {"states": s.states, "inputs": s.inputs, "A": s.A.tolist(), "B": s.B.tolist()}


@pytest.mark.parametrize("axes", ["stability", "body"])
def test_linearize_equals_the_cli_json(build_up_file, axes):
    expected = cli_json("linearize", build_up_file, "--axes", axes)
    model = flightsim.load(build_up_file).trim().linearize(axes=axes)
    assert model.axes == expected["axes"] == axes
    for key in ("full", "longitudinal", "lateral"):
        assert_json_equal(system_dict(getattr(model, key)), expected[key], key)
    # The model's own A, B are the full 12-state ones.
    assert model.states == model.full.states and np.array_equal(model.A, model.full.A)
    assert model.A.shape == (12, 12) and model.B.shape == (12, 4)


def test_a_derivatives_file_gives_its_analytic_model(derivatives_file):
    expected = cli_json("linearize", derivatives_file)
    model = flightsim.load(derivatives_file).reference().linearize()
    assert expected["full"] is None and model.full is None
    for key in ("longitudinal", "lateral"):
        assert_json_equal(system_dict(getattr(model, key)), expected[key], key)
    # Without a full model, A and B are the two blocks side by side.
    assert model.states == ["u", "w", "q", "theta", "v", "p", "r", "phi", "psi"]
    assert model.inputs == ["elevator", "throttle", "aileron", "rudder"]
    assert np.array_equal(model.A[:4, :4], model.longitudinal.A)
    assert np.array_equal(model.A[4:, 4:], model.lateral.A)
    assert not model.A[:4, 4:].any() and not model.A[4:, :4].any()
    assert np.array_equal(model.B[:4, :2], model.longitudinal.B)
    assert np.array_equal(model.B[4:, 2:], model.lateral.B)
    assert not model.B[:4, 2:].any() and not model.B[4:, :2].any()


def test_to_control_names_states_inputs_and_outputs():
    model = flightsim.load(DATA / "b747-cruise.yaml").trim().linearize()
    sys = model.longitudinal.to_control()
    assert sys.state_labels == ["u", "w", "q", "theta"]
    assert sys.input_labels == ["elevator", "throttle"]
    assert sys.output_labels == ["u", "w", "q", "theta"]
    assert np.array_equal(sys.A, model.longitudinal.A)
    assert np.array_equal(sys.B, model.longitudinal.B)
    assert np.array_equal(sys.C, np.eye(4)) and not sys.D.any()
    full = model.to_control()
    assert full.state_labels == model.states and full.input_labels == model.inputs


def outputs_dict(outputs):
    return {k: v.tolist() if hasattr(v, "tolist") else v for k, v in outputs.items()}


@pytest.mark.parametrize("axes", ["stability", "body"])
@pytest.mark.parametrize("sensor_x", [None, 2.5])
def test_outputs_equal_the_cli_json(build_up_file, axes, sensor_x):
    flags = [] if sensor_x is None else ["--sensor-x", str(sensor_x)]
    expected = cli_json("linearize", build_up_file, "--axes", axes, *flags)["outputs"]
    op = flightsim.load(build_up_file).trim()
    model = op.linearize(axes=axes) if sensor_x is None else op.linearize(axes, sensor_x)
    assert_json_equal(outputs_dict(model.outputs), expected, "outputs")


def test_a_derivatives_file_has_no_outputs(derivatives_file):
    assert cli_json("linearize", derivatives_file)["outputs"] is None
    model = flightsim.load(derivatives_file).reference().linearize()
    assert model.outputs is None
    assert model.to_control().output_labels == model.states


def test_to_control_has_the_output_signals_after_the_states():
    model = flightsim.load(DATA / "b747-cruise.yaml").trim().linearize(axes="body")
    sys = model.to_control()
    signals = ["nz", "nz_sensor", "altitude", "gamma", "ay", "V", "alpha", "beta"]
    assert model.outputs["signals"] == signals
    assert sys.output_labels == model.states + signals
    # In body axes the outputs' C and D are the JSON's, as they are.
    assert np.array_equal(sys.C[:12], np.eye(12)) and not sys.D[:12].any()
    assert np.array_equal(sys.C[12:], model.outputs["C"])
    assert np.array_equal(sys.D[12:], model.outputs["D"])


@pytest.mark.parametrize("name", ["b747-cruise.yaml", "cessna172.yaml"])
def test_output_signals_are_the_same_physical_signals_in_either_axes(name):
    # An output signal (nz, gamma, ...) is a property of the flight, not of the axes its state is
    # written in: elevator -> signal frequency responses of the stability-axes and body-axes
    # models agree. 1e-7 relative: the two models are separate central-difference
    # linearizations, related by a numeric change of frame (steps 1e-5 rad: error ~1e-10) while
    # the stability-axes C uses the exact one; measured agreement 2e-10. The body-axes C used
    # unchanged on the stability-axes states (the error this guards against) is off by more than
    # 1e-5 (measured 1.7e-5 for the 747's nz, more for the others), checked so that the
    # comparison can fail.
    op = flightsim.load(DATA / name).trim()
    body = op.linearize(axes="body").to_control()
    model = op.linearize()
    s = 1j * np.logspace(-2, 1, 7)

    def worst(system):
        """The largest relative difference from the body-axes responses over the signals."""
        out = 0.0
        for signal in model.outputs["signals"]:
            expected = body[signal, "elevator"](s)
            error = np.abs(system[signal, "elevator"](s) - expected).max()
            out = max(out, error / np.abs(expected).max())
        return out

    assert worst(model.to_control()) <= 1e-7
    assert worst(control_system(model, model.outputs["C"])) > 1e-5


def control_system(model, C):
    import control

    return control.ss(model.A, model.B, C, model.outputs["D"], inputs=model.inputs,
                      outputs=model.outputs["signals"])
