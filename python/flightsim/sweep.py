"""Trim and modes over a grid of conditions and loadings, on local threads or on a Dask
cluster."""

import os

from . import _flightsim
from ._numbers import number, number_list, optional_number
from .aircraft import _cg

# The grid's axes in its nested order (the compiled sweep's keywords): the altitude, the speed
# or the Mach number, the mass, the centre of mass in metres or in fractions of the chord.
_AXES = ("altitudes", "speeds", "machs", "masses", "cgs", "cg_macs")


def _is_grid(v):
    """Whether a loading keyword is a grid axis (a list, tuple or array), not one value."""
    if v is None or isinstance(v, str):
        return False
    try:
        iter(v)
    except TypeError:
        return False
    return True


def _loading(mass, cg):
    """The compiled sweep's loading keywords: one ``mass`` and ``cg`` for every point (as
    Aircraft.trim reads them), or grid axes ``masses`` and ``cgs`` (metres) or ``cg_macs``
    (fractions of the chord, from strings "25%")."""
    out = {"mass": None, "cg": None, "cg_mac": None}
    if _is_grid(mass):
        out["masses"] = number_list("mass", mass)
    elif mass is not None:
        out["mass"] = number("mass", mass)
    if _is_grid(cg):
        values = [_cg(c) for c in cg]
        if any(metres is None for metres, _ in values) and \
                any(fraction is None for _, fraction in values):
            raise _flightsim.InputError(
                "cg: a grid is in metres or in percentages of the mean aerodynamic chord, not "
                "both")
        if values and values[0][0] is None:
            out["cg_macs"] = [fraction for _, fraction in values]
        else:
            out["cgs"] = [metres for metres, _ in values]
    else:
        out["cg"], out["cg_mac"] = _cg(cg)
    return out


def _chunk(path, grid, flight):
    """One chunk of the grid, solved in a worker: the axes ``grid`` (the compiled sweep's
    keywords, one of them a slice of the chunked axis); the file read in the worker.
    ``flight``: the glide and fixed-loading keywords of the compiled sweep."""
    native, _ = _flightsim.load(path)
    return _flightsim.sweep(native, threads=1, **grid, **flight)


def _chunks(grid, size):
    """The grid split along its outermost axis of more than one value into slices of ``size``
    values: every axis outside it has one value at most, so the chunks, one after the other,
    are the grid in its nested order. One chunk where no axis has more than one value."""
    for axis in _AXES:
        values = grid[axis]
        if len(values) > 1:
            return [dict(grid, **{axis: values[i:i + size]})
                    for i in range(0, len(values), size)]
    return [grid]


def sweep(path, altitude=None, speed=None, mach=None, client=None, chunk_altitudes=1,
          glide=False, throttle=None, mass=None, cg=None):
    """Trim and modes at every point of ``altitude`` x (``speed`` or ``mach``) x ``mass`` x
    ``cg``, in that nested order, at the file's condition otherwise (straight flight): a list
    with one dict per point in grid order, equal point by point to ``flightsim sweep
    --json``'s ``points`` (``condition``, the loading where one is given: ``mass``, ``cg`` or
    ``cg_mac``, then ``trim``, ``modes``, ``static_margin`` and, where the file has
    ``flying_qualities``, ``handling_qualities`` with the MIL-F-8785C Levels; or ``error`` for
    a point without trim).

    ``altitude``, ``speed``, ``mach``: lists (or arrays) of m, m/s, Mach; one value or None:
    the file's. ``mass`` (kg) and ``cg`` (m aft of the file's centre of mass, or a string
    "25%" of the mean aerodynamic chord) as :meth:`Aircraft.trim`'s: one value is the loading
    of every point (``--mass VALUE``; refused at once where the aircraft refuses it), a list or
    array is a grid axis (``--mass START:STOP:STEP``, ``--cg`` likewise; all metres or all
    percentages), where a loading the aircraft refuses is that point's ``error``. ``glide`` and
    ``throttle`` are :meth:`Aircraft.trim`'s, at every point (``--glide``, ``--throttle``).

    Without ``client``, the library's threaded sweep on every core of this machine. With a
    ``dask.distributed.Client``, the grid is split into chunks along its outermost axis of more
    than one value (the altitude, else the speed or Mach number, the mass, the cg), of
    ``chunk_altitudes`` values of that axis each, each chunk one sweep in a worker (which reads
    the file itself, so ``path`` must be readable there), gathered back in grid order.

    Raises :class:`flightsim.InputError` before any work for a grid past the library's cap,
    both ``speed`` and ``mach``, a stability-derivatives file or a coupled flight.
    """
    path = os.fspath(path)
    loading = _loading(mass, cg)
    grid = {"altitudes": number_list("altitude", altitude),
            "speeds": number_list("speed", speed), "machs": number_list("mach", mach),
            "masses": loading.pop("masses", []), "cgs": loading.pop("cgs", []),
            "cg_macs": loading.pop("cg_macs", [])}
    flight = dict(glide=bool(glide), throttle=optional_number("throttle", throttle), **loading)
    chunks = _chunks(grid, max(1, int(chunk_altitudes)))
    if client is None or len(chunks) == 1:
        native, _ = _flightsim.load(path)
        return _flightsim.sweep(native, threads=0, **grid, **flight)
    # Refuse a bad request here, at once, as the local sweep does: the grid's size, and what
    # its first point refuses (both speeds and machs, a derivatives file, a coupled flight).
    points = 1
    for axis in ("altitudes", "masses"):
        points *= max(1, len(grid[axis]))
    points *= max(1, len(grid["speeds"]) + len(grid["machs"]))
    points *= max(1, len(grid["cgs"]) + len(grid["cg_macs"]))
    if points > _flightsim.max_sweep_points():
        raise _flightsim.InputError(
            f"sweep: {points} points, at most {_flightsim.max_sweep_points()}")
    _chunk(path, {axis: values[:1] for axis, values in grid.items()}, flight)
    futures = client.map(_chunk, [path] * len(chunks), chunks, [flight] * len(chunks),
                         pure=False)
    return [point for chunk in client.gather(futures) for point in chunk]
