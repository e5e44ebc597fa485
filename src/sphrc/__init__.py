"""sphrc: total-Lagrangian SPH for reinforced-concrete beams under drop-weight impact."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("sphrc")
except PackageNotFoundError:  # running from a source tree without installation
    __version__ = "0.0.0+unknown"

import hashlib as _hashlib
import os as _os
from pathlib import Path as _Path

import numba as _numba
import numba.core.config as _numba_config


def _source_hash():
    """Hash of every module of the package: the key of its numba cache directory."""
    h = _hashlib.sha256()
    for path in sorted(_Path(__file__).parent.rglob("*.py")):
        h.update(path.name.encode())
        h.update(path.read_bytes())
    return h.hexdigest()[:16]


# numba's on-disk cache keys a kernel on its own file only, so an edit in a callee's module (or in
# the state layout a kernel reads) would be missed. Every kernel of the package therefore caches
# in a directory keyed on a hash of all package sources: any edit compiles everything afresh.
_base = _os.environ.get("SPHRC_NUMBA_CACHE_BASE") or str(_Path(__file__).parent / "__pycache__")
_numba_config.CACHE_DIR = str(_Path(_base) / f"numba-{_source_hash()}")

# reproducible runs: parallel reductions with a static schedule (OpenMP or workqueue) give the
# same bits for the same thread count; TBB's work stealing would not
_numba.config.THREADING_LAYER_PRIORITY = ["omp", "workqueue", "tbb"]

# OpenMP threads that spin at the ~20 barriers of a step starve when the cores are shared (a CI
# runner with parallel test workers, a shared node): a 2-thread run on a loaded 2-core machine took
# 160-220 s spinning against 12-17 s sleeping (docs/performance.md). Set OMP_WAIT_POLICY=ACTIVE to
# spin on dedicated cores. Read by libgomp when numba first loads its OpenMP layer, after this.
_os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
