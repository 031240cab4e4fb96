"""Time responses (step, impulse, doublet, an input history) as pandas DataFrames."""

import io
import numbers
import os

from . import _flightsim
from ._numbers import number, number_list, optional_number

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

    if not isinstance(inputs, pd.DataFrame):
        frame = pd.DataFrame(_history_columns(inputs))
    else:
        _history_columns({str(k): inputs[k].tolist() for k in inputs.columns})
        frame = inputs
    out = io.StringIO()
    frame.to_csv(out, index=False, float_format="%.17g", lineterminator="\n")
    return out.getvalue()


def _history_columns(inputs):
    """The columns of a history given as a mapping, each a list of numbers (NaN is left to the
    reader, which names its line), all of one length; else an InputError saying which."""
    try:
        mapping = dict(inputs)
    except (TypeError, ValueError):
        raise _flightsim.InputError(
            "inputs: must be a path, a DataFrame or a mapping of columns, got "
            f"{type(inputs).__name__}") from None
    columns = {}
    for name, column in mapping.items():
        if column is None or isinstance(column, (str, bytes, bytearray, numbers.Number)):
            raise _flightsim.InputError(
                f"inputs: column '{name}' must be a list of numbers, got "
                f"{type(column).__name__} {column!r:.40}")
        values = list(column)
        for row, value in enumerate(values):
            if not isinstance(value, numbers.Real) or isinstance(value, bool):
                raise _flightsim.InputError(
                    f"inputs: column '{name}', row {row}: must be a number, got "
                    f"{type(value).__name__} {value!r:.40}")
        columns[str(name)] = [float(v) for v in values]
    lengths = {name: len(values) for name, values in columns.items()}
    if len(set(lengths.values())) > 1:
        raise _flightsim.InputError(
            "inputs: the columns must have the same length, got " +
            ", ".join(f"{name} {n}" for name, n in lengths.items()))
    return columns


def respond(point, model, shape, duration, rate, rtol, atol, method, wind, outputs, sensor_x,
            **inputs):
    """Runs a response of the compiled operating point ``point.native`` and returns it as a
    DataFrame (raises NoSolutionError with the frame as ``.response`` where a run stops)."""
    import pandas as pd

    nonlinear, linear = _runs(model, point.trimmed, point.aircraft.name)
    for keyword in ("amplitude", "width", "start"):
        if keyword in inputs:
            inputs[keyword] = number(keyword, inputs[keyword])
    if wind is not None:
        wind = number_list("wind", wind)
        if len(wind) != 3:
            raise _flightsim.InputError(f"wind: must be 3 numbers (x, y, z, m/s), got {len(wind)}")
    native = _flightsim.respond(
        point._native, shape, duration=optional_number("duration", duration),
        rate=optional_number("rate", rate), rtol=number("rtol", rtol), atol=number("atol", atol),
        method=str(method), wind=wind, nonlinear=nonlinear,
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
