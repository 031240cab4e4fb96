"""Time responses (step, impulse, doublet, an input history) as pandas DataFrames."""

import io
import os

from . import _flightsim

MODELS = ("nonlinear", "linear", "compare")


def _runs(model, trimmed, aircraft_name):
    """(nonlinear, linear) of the ``model`` keyword; a derivatives file runs the linear model
    only, as the command line's ``--linear``."""
    if model not in MODELS:
        raise _flightsim.InputError(
            f"model: must be 'nonlinear', 'linear' or 'compare', got {model!r}")
    if not trimmed and model != "linear":
        raise _flightsim.InputError(
            f"{aircraft_name}: model={model!r} needs an `aerodynamics` block; a "
            "stability-derivatives file runs model='linear'")
    return model != "linear", model != "nonlinear"


def _stop_message(native, both):
    """Why a run ended early, in the command line's words (None: it ran its duration)."""
    parts = []
    for run in ("nonlinear", "linear"):
        stop = native["stop_" + run]
        if stop is not None:
            which = f"the {run} run " if both else ""
            parts.append(f"{which}left the model's validity at t = {stop['t']:.4g} s: "
                         f"{stop['reason']}")
    if not parts:
        return None
    message = "; ".join(parts)
    return message + " (the comparison ends there)" if both else message


def _history_csv(inputs):
    """The text of an input history in the CSV form of ``flightsim sim --inputs``, from a
    DataFrame or a mapping of equal-length columns (``t`` and any of ``elevator``,
    ``aileron``, ``rudder``, ``throttle``, ``wind_x``, ``wind_y``, ``wind_z``)."""
    import pandas as pd

    frame = inputs if isinstance(inputs, pd.DataFrame) else pd.DataFrame(dict(inputs))
    out = io.StringIO()
    frame.to_csv(out, index=False, float_format="%.17g", lineterminator="\n")
    return out.getvalue()


def respond(point, model, shape, duration, rate, rtol, atol, method, wind, outputs, sensor_x,
            **inputs):
    """Runs a response of the compiled operating point ``point.native`` and returns it as a
    DataFrame (raises NoSolutionError with the frame as ``.response`` where a run stops)."""
    import pandas as pd

    nonlinear, linear = _runs(model, point.trimmed, point.aircraft.name)
    native = _flightsim.respond(
        point._native, shape, duration=None if duration is None else float(duration),
        rate=None if rate is None else float(rate), rtol=float(rtol), atol=float(atol),
        method=str(method), wind=None if wind is None else [float(w) for w in wind], nonlinear=nonlinear,
        linear=linear, outputs=outputs, sensor_x=sensor_x, **inputs)
    frame = pd.DataFrame(native["columns"])
    frame.attrs.update(model=model, stats=native["stats"], start=native["start"])
    stop = _stop_message(native, nonlinear and linear)
    if stop is not None:
        error = _flightsim.NoSolutionError(stop)
        error.response = frame
        raise error
    return frame


def history_inputs(inputs):
    """The keywords of _flightsim.respond for ``inputs``: a path to a CSV file, or columns."""
    if isinstance(inputs, (str, os.PathLike)):
        return {"history_path": os.fspath(inputs)}
    return {"history": _history_csv(inputs), "source": "inputs"}
