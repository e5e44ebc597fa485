"""JIS deformed reinforcing bars: nominal diameter (m) and cross-sectional area (m^2)
(model-notes section 5)."""

JIS_BARS = {
    "D10": (9.53e-3, 71.33e-6),
    "D13": (12.7e-3, 126.7e-6),
    "D16": (15.9e-3, 198.6e-6),
    "D22": (22.2e-3, 387.1e-6),
}


def bar_area(size):
    """Nominal cross-sectional area of a JIS bar size such as 'D16', m^2."""
    return JIS_BARS[size][1]


def bar_diameter(size):
    """Nominal diameter of a JIS bar size, m."""
    return JIS_BARS[size][0]
