"""Trim and modes over a grid of conditions, on local threads or on a Dask cluster."""

import os

from . import _flightsim
from .aircraft import _cg


def _values(v):
    return [] if v is None else [float(x) for x in (v if hasattr(v, "__iter__") else [v])]


def _chunk(path, altitudes, speeds, machs, flight):
    """One chunk of the grid, solved in a worker: one altitude row of the grid (or several
    altitudes), the whole speed (or Mach) axis; the file read in the worker. ``flight``: the
    glide and loading keywords of the compiled sweep."""
    native, _ = _flightsim.load(path)
    return _flightsim.sweep(native, altitudes, speeds, machs, 1, **flight)


def sweep(path, altitude=None, speed=None, mach=None, client=None, chunk_altitudes=1,
          glide=False, throttle=None, mass=None, cg=None):
    """Trim and modes at every point of ``altitude`` x (``speed`` or ``mach``) (lists of m,
    m/s, Mach; one value or None: the file's), in that nested order, at the file's condition
    otherwise (straight flight): a list with one dict per point in grid order, equal point by
    point to ``flightsim sweep --json``'s ``points`` (``condition``, then ``trim`` and
    ``modes``, or ``error`` for a point without trim). ``glide``, ``throttle``, ``mass`` and
    ``cg`` are :meth:`Aircraft.trim`'s, at every point (``--glide``, ``--throttle``,
    ``--mass``, ``--cg``).

    Without ``client``, the library's threaded sweep on every core of this machine. With a
    ``dask.distributed.Client``, the grid is split into chunks of ``chunk_altitudes``
    altitudes each (the whole speed axis), each chunk one sweep in a worker (which reads the
    file itself, so ``path`` must be readable there), gathered back in grid order.

    Raises :class:`flightsim.InputError` before any work for a grid past the library's cap,
    both ``speed`` and ``mach``, a stability-derivatives file or a coupled flight.
    """
    path = os.fspath(path)
    altitudes, speeds, machs = _values(altitude), _values(speed), _values(mach)
    cg_metres, cg_mac = _cg(cg)
    flight = {"glide": glide, "throttle": throttle, "mass": mass, "cg": cg_metres,
              "cg_mac": cg_mac}
    if client is None or not altitudes:
        native, _ = _flightsim.load(path)
        return _flightsim.sweep(native, altitudes, speeds, machs, 0, **flight)
    # Refuse a bad request here, at once, as the local sweep does: the grid's size, and what
    # its first point refuses (both speeds and machs, a derivatives file, a coupled flight).
    points = len(altitudes) * max(1, len(speeds) + len(machs))
    if points > _flightsim.max_sweep_points():
        raise _flightsim.InputError(
            f"sweep: {points} points, at most {_flightsim.max_sweep_points()}")
    _chunk(path, altitudes[:1], speeds[:1], machs[:1], flight)
    step = max(1, int(chunk_altitudes))
    chunks = [altitudes[i:i + step] for i in range(0, len(altitudes), step)]
    futures = client.map(_chunk, [path] * len(chunks), chunks, [speeds] * len(chunks),
                         [machs] * len(chunks), [flight] * len(chunks), pure=False)
    return [point for chunk in client.gather(futures) for point in chunk]
