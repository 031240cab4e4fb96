"""flightsim: trim, linear models and modal analysis of rigid aircraft, from Python.

SI units and radians throughout, as in flightsim's files and JSON::

    import flightsim
    ac = flightsim.load("data/b747-cruise.yaml")
    op = ac.trim()                     # OperatingPoint: op.alpha, op.elevator, op.as_dict()
    lin = op.linearize()               # LinearModel: lin.A, lin.B, lin.outputs, lin.to_control()
    for mode in op.modes():            # Mode: name, eigenvalue, omega_n, zeta, period, ...
        print(mode.name, mode.omega_n, mode.zeta)
    frame = op.step("elevator", 0.0175, duration=60, model="compare")  # pandas DataFrame
    glide = flightsim.load("data/ask21.yaml").trim()  # a glide: glide.gamma solved
    aft = ac.trim(mass=300000, cg=0.5)   # another loading: kg, m aft (or "25%" of the MAC)

Errors: :class:`InputError` (a ``ValueError``: bad file or argument, the command line's exit
status 1) and :class:`NoSolutionError` (a ``RuntimeError``: no trim, the command line's exit
status 2), each with flightsim's one-line message.
"""

from ._flightsim import InputError, NoSolutionError
from .aircraft import Aircraft, OperatingPoint, load
from .linear import LinearModel, LinearSystem
from .modes import Mode
from .sweep import sweep

InputError.__doc__ = "Bad input (file, key, value or argument): flightsim's exit status 1."
NoSolutionError.__doc__ = "A well-posed request with no solution (no trim): exit status 2."

__all__ = [
    "Aircraft",
    "InputError",
    "LinearModel",
    "LinearSystem",
    "Mode",
    "NoSolutionError",
    "OperatingPoint",
    "load",
    "sweep",
]
