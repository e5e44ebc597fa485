"""Reinforcing bars: JIS deformed bars by size name, or round bars by nominal diameter.

JIS G 3112 nominal diameters and areas: D10 9.53 mm / 71.33 mm^2, D13 12.7 / 126.7, D16 15.9 /
198.6, D22 22.2 / 387.1. A bar given by ``diameter`` has the area pi d^2 / 4.
"""

import math

from .config import ConfigError

JIS_BARS = {
    "D10": (9.53e-3, 71.33e-6),
    "D13": (12.7e-3, 126.7e-6),
    "D16": (15.9e-3, 198.6e-6),
    "D22": (22.2e-3, 387.1e-6),
}


def bar_section(entry, key):
    """(label, diameter m, area m^2) of a bar layer or stirrup entry holding either ``size`` (a
    JIS name) or ``diameter``; ``key`` names the entry in errors."""
    if ("size" in entry) == ("diameter" in entry):
        raise ConfigError(f"config section '{key}' needs exactly one of 'size' (JIS: {sorted(JIS_BARS)}) "
                          f"or 'diameter' (m); it has {sorted(k for k in ('size', 'diameter') if k in entry) or 'neither'}")
    if "diameter" in entry:
        d = float(entry["diameter"])
        return f"{d * 1e3:g} mm", d, math.pi * d * d / 4
    if entry["size"] not in JIS_BARS:
        raise ConfigError(f"config key '{key}.size' = {entry['size']!r} is not allowed: must be one of "
                          f"{sorted(JIS_BARS)} (or give 'diameter')")
    d, area = JIS_BARS[entry["size"]]
    return entry["size"], d, area
