"""The modes of the longitudinal and lateral blocks, as ``flightsim modes --json``.

:class:`Mode` is compiled (python/src/module.cpp): :meth:`OperatingPoint.modes` returns its
objects without building the JSON's dicts, which its properties and ``as_dict()`` build on
access from the analysis they share.
"""

from ._flightsim import Mode

__all__ = ["Mode"]
