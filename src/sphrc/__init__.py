"""sphrc: total-Lagrangian SPH for reinforced-concrete beams under drop-weight impact."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("sphrc")
except PackageNotFoundError:  # running from a source tree without installation
    __version__ = "0.0.0+unknown"
