"""sphrc: total-Lagrangian SPH for reinforced-concrete beams under drop-weight impact."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("sphrc")
except PackageNotFoundError:  # running from a source tree without installation
    __version__ = "0.0.0+unknown"

import numba as _numba

# reproducible runs: parallel reductions with a static schedule (OpenMP or workqueue) give the
# same bits for the same thread count; TBB's work stealing would not
_numba.config.THREADING_LAYER_PRIORITY = ["omp", "workqueue", "tbb"]
