"""Derivatives, transfer functions, frequency responses and loops of an operating point, as
``flightsim derivs``, ``tf``, ``freq`` and ``loop`` compute them."""

from . import _flightsim
from ._numbers import integer, number, optional_number


def transfer_function(point, input, output, as_dict):
    """A python-control ``TransferFunction`` (or with ``as_dict`` the content of
    ``tf --json``: numerator, denominator, poles, zeros, gain, dc_gain)."""
    native = _flightsim.transfer(point, input, output)
    if as_dict:
        return native
    import control

    return control.tf(native["numerator"], native["denominator"], inputs=[input],
                      outputs=[output])


def frequency_response(point, input, output, wmin, wmax, points):
    """The Bode data as a DataFrame with ``freq``'s CSV columns (frequency rad/s, magnitude_db,
    phase_deg unwrapped); its ``attrs`` hold ``freq --json``'s figures (gain_crossovers,
    resonances, bandwidth), input and output."""
    import pandas as pd

    grid = _flightsim.log_space(number("wmin", wmin), number("wmax", wmax),
                                integer("points", points))
    native = _flightsim.transfer(point, input, output, grid)
    frame = pd.DataFrame({k: native[k] for k in ("frequency", "magnitude_db", "phase_deg")})
    frame.attrs.update({k: native[k] for k in ("input", "output", "gain_crossovers",
                                               "resonances", "bandwidth")})
    return frame


def _measure(output, measure):
    if (output is None) == (measure is None):
        raise _flightsim.InputError("output or measure: name the measured signal (one of them)")
    if output is not None:
        return [(output, 1.0)]
    return [(str(k), number(f"measure[{k!r}]", v)) for k, v in dict(measure).items()]


def _native_design(design):
    """The design keywords as the compiled loop takes them (sign an int, the *_on names)."""
    return {k: (integer(k, v) if k == "sign" else str(v) if k.endswith("_on") else number(k, v))
            for k, v in design.items()}


def _sensor_x(sensor_x):
    return optional_number("sensor_x", sensor_x)


def loop(point, input, output, measure, kp, ki, kd, reference, sensor_x=None, disturbance=None,
         disturbance_amplitude=1.0, **design):
    """``loop --json``'s content (input, output, pid, open_loop, closed_loop with its step, or
    with a ``disturbance`` the regulator view, design) and
    ``open_loop_system``, the open loop L(s) as a python-control ``StateSpace``."""
    import control

    kp, ki, kd = number("kp", kp), number("ki", ki), number("kd", kd)
    reference = number("reference", reference)
    disturbance_amplitude = number("disturbance_amplitude", disturbance_amplitude)
    native = _flightsim.loop(point, input, _measure(output, measure), kp=kp, ki=ki, kd=kd,
                             reference=reference, sensor_x=_sensor_x(sensor_x),
                             disturbance=None if disturbance is None else str(disturbance),
                             disturbance_amplitude=disturbance_amplitude,
                             **_native_design(design))
    system = native.pop("open_loop_system")
    if disturbance is None:
        closed = dict(native["closed_loop"],
                      step=dict(reference=reference, **native["step"]))
    else:
        regulator = native["disturbance"]
        closed = dict(native["closed_loop"],
                      disturbance=dict(kind=str(disturbance),
                                       amplitude=disturbance_amplitude,
                                       **regulator["closed_loop"],
                                       open_loop=regulator["open_loop"]))
    out = {"input": input, "output": native["output"],
           "pid": {"kp": kp, "ki": ki, "kd": kd},
           "open_loop": native["open_loop"], "closed_loop": closed,
           "design": dict(sign=design.pop("sign"), **design, gust=native["gust"] or "none")}
    out["open_loop_system"] = control.ss(system["A"], system["B"].reshape(-1, 1),
                                         system["C"].reshape(1, -1), [[system["D"]]],
                                         inputs=["e"], outputs=["L"])
    return out


def root_locus(point, input, output, measure, kp, ki, kd, min_gain, max_gain, points,
               sensor_x=None, **design):
    """``loop --locus --json``'s content: input, output and ``locus`` (``gains``, a NumPy
    array, and ``branches``: per closed-loop pole its ``mode``, ``poles`` a complex NumPy array
    over the gains and ``crossings`` of the imaginary axis: gain, frequency,
    into_right_half_plane)."""
    import numpy as np

    native = _flightsim.root_locus(point, input, _measure(output, measure),
                                   kp=number("kp", kp), ki=number("ki", ki), kd=number("kd", kd),
                                   sensor_x=_sensor_x(sensor_x),
                                   min_gain=number("min_gain", min_gain),
                                   max_gain=number("max_gain", max_gain),
                                   points=integer("points", points), **_native_design(design))
    branches = [dict(mode=b["mode"], poles=np.array(b["poles"], dtype=complex),
                     crossings=b["crossings"]) for b in native["branches"]]
    return {"input": input, "output": native["output"],
            "locus": {"gains": np.array(native["gains"]), "branches": branches}}
