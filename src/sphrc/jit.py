"""The numba options of every kernel of the package, in one place.

All kernels cache on disk (in the directory keyed on the package's sources, see __init__.py).
Fast-math is limited to contraction (FMA), reciprocal approximation and signed zeros: no
``nnan``/``ninf`` (NaNs must propagate to be caught) and no reassociation (with it, a run whose
kernels came from the cache differed in the last bits from one that had just compiled them).
"""

from numba import njit

FASTMATH = {"contract", "arcp", "nsz"}


def kernel(parallel=False, inline="never", fastmath=False):
    """The decorator of a package kernel: ``njit(cache=True, ...)`` with the package's options."""
    return njit(cache=True, parallel=parallel, inline=inline, fastmath=FASTMATH if fastmath else False)
