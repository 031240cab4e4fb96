"""The numeric keywords of the public calls, checked before they reach the compiled module: a
number (int, float, a NumPy scalar) is taken as a float; anything else (a string, bytes, None
where a number is required, a list where one number goes) is an InputError naming the keyword,
never a string iterated character by character nor a TypeError listing a C++ signature."""

import math
import numbers

from ._flightsim import InputError

# The largest |integer| a keyword such as points or sign takes (a C++ int).
_INT_LIMIT = 2**31 - 1


def _describe(value):
    text = repr(value)
    return f"{type(value).__name__} {text if len(text) <= 40 else text[:37] + '...'}"


def number(keyword, value):
    """``value`` as a float, or InputError naming ``keyword``."""
    if isinstance(value, numbers.Real) and not isinstance(value, bool):
        return float(value)
    raise InputError(f"{keyword}: must be a number, got {_describe(value)}")


def optional_number(keyword, value):
    """None stays None; anything else as :func:`number`."""
    return None if value is None else number(keyword, value)


def integer(keyword, value):
    """``value`` as an int (a whole number within a C++ int), or InputError naming ``keyword``."""
    if isinstance(value, numbers.Integral) and not isinstance(value, bool):
        result = int(value)
    elif isinstance(value, numbers.Real) and not isinstance(value, bool) and \
            math.isfinite(value) and float(value).is_integer():
        result = int(value)
    else:
        raise InputError(f"{keyword}: must be a whole number, got {_describe(value)}")
    if abs(result) > _INT_LIMIT:
        raise InputError(f"{keyword}: must be within +-{_INT_LIMIT}, got {result:.6g}")
    return result


def number_list(keyword, value):
    """One number or a sequence of numbers (list, tuple, array) as a list of floats; None is the
    empty list. A string is refused, not iterated."""
    if value is None:
        return []
    if isinstance(value, (str, bytes, bytearray)):
        raise InputError(f"{keyword}: must be a number or a list of numbers, got "
                         f"{_describe(value)}")
    if isinstance(value, numbers.Real) and not isinstance(value, bool):
        return [float(value)]
    try:
        items = list(value)
    except TypeError:
        raise InputError(f"{keyword}: must be a number or a list of numbers, got "
                         f"{_describe(value)}") from None
    return [number(f"{keyword}[{i}]", x) for i, x in enumerate(items)]
