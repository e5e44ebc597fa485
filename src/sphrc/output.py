"""netCDF output with CF attributes, written atomically (temporary file, then rename)."""

import datetime
import os
import platform
import resource
import subprocess
import sys
import tempfile
from pathlib import Path

import numba
import numpy as np

from . import __version__
from .config import dump_yaml


def git_revision():
    """The git revision of the source tree, or 'unknown' outside a checkout."""
    try:
        out = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=Path(__file__).parent,
                             capture_output=True, text=True, timeout=5)
        return out.stdout.strip() if out.returncode == 0 and out.stdout.strip() else "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def _threading_layer():
    try:
        return numba.threading_layer()
    except ValueError:  # no parallel kernel has run in this process
        return "none used"


def provenance(config, **extra):
    """Global attributes: CF conventions, history, config, code and library versions."""
    now = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    attrs = {
        "Conventions": "CF-1.10",
        "history": f"{now}: {' '.join(sys.argv)}",
        "source": f"sphrc {__version__} (total-Lagrangian SPH)",
        "sphrc_version": __version__,
        "git_revision": git_revision(),
        "numba_version": numba.__version__,
        "numpy_version": np.__version__,
        "python_version": platform.python_version(),
        "numba_threads": numba.get_num_threads(),
        "numba_threading_layer": _threading_layer(),
        "peak_memory_mb": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1),
        "config": dump_yaml(config),
    }
    attrs.update({k: (v if isinstance(v, (str, int, float)) else str(v)) for k, v in extra.items()})
    return attrs


def write_netcdf(ds, path):
    """Write ``ds`` to ``path`` atomically: a crash never leaves a partial file under ``path``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=path.parent)
    os.close(fd)
    try:
        encoding = {v: {"zlib": True, "complevel": 4} for v in ds.data_vars
                    if ds[v].dtype.kind in "fiu"}
        ds.to_netcdf(tmp, engine="netcdf4", encoding=encoding)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
