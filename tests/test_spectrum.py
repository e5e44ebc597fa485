"""Zero-energy modes of the nodal integration and their hourglass control (Belytschko & Xiao
2002; Ganzenmueller 2015).

Reference: the eigen-spectrum of the discrete stiffness of a free 14 x 6 x 6 steel block with
the default (quadratic) weights (see spectrum.py). A rough mode is one with less than half of
its norm in the span of polynomial fields of degree <= 3; the first bending mode is smooth
(> 90 %).
"""

import numpy as np
import pytest

from spectrum import block, odd_even, spectrum

SHAPE = (14, 6, 6)


@pytest.fixture(scope="module")
def stabilised():
    return spectrum(block(SHAPE, hourglass=1.0)), block(SHAPE).particles


def _modes(w2, smooth):
    nonrigid = np.nonzero(w2 > 1e-6 * w2.max())[0]
    return nonrigid, nonrigid[smooth[nonrigid] < 0.5], nonrigid[smooth[nonrigid] > 0.9]


def test_no_rough_mode_is_softer_than_the_first_bending_mode(stabilised):
    # acceptance: no non-rigid mode softer than the first smooth bending mode. Tolerance: the
    # lowest rough mode at least 4 times stiffer in w^2 (measured 5.2 at the default alpha = 1,
    # 7.5 at 2)
    (w2, _, smooth, _), _ = stabilised
    nonrigid, rough, sm = _modes(w2, smooth)
    assert nonrigid.size == w2.size - 6  # six rigid-body modes, no other zero mode
    assert nonrigid[0] == sm[0]  # the softest deformation mode is smooth
    assert w2[rough[0]] > 4.0 * w2[sm[0]]


def test_the_odd_even_pattern_carries_energy(stabilised):
    # the checkerboard pattern's Rayleigh quotient is at least 20 times the first bending
    # mode's (measured 97)
    (w2, _, smooth, K), particles = stabilised
    _, _, sm = _modes(w2, smooth)
    u = odd_even(particles.X, particles.spacing)
    assert u @ K @ u > 20.0 * w2[sm[0]]


def test_without_hourglass_control_rough_modes_are_the_softest():
    # the negative control, so that the tests above can fail: without control the softest
    # deformation mode is rough with quadratic weights (its w^2 0.46 of the first bending
    # mode's) and with linear weights tens of rough modes lie below it (36 on 10 x 5 x 5)
    w2, _, smooth, _ = spectrum(block(SHAPE, hourglass=0.0))
    nonrigid, rough, sm = _modes(w2, smooth)
    assert rough[0] < sm[0]
    w2, _, smooth, _ = spectrum(block((10, 5, 5), correction="linear", hourglass=0.0))
    nonrigid, rough, sm = _modes(w2, smooth)
    assert (rough < sm[0]).sum() > 10


def test_hourglass_control_barely_stiffens_the_bending_mode():
    # alpha = 1 raises the first bending w^2 by < 2 % over alpha = 0 (measured 1.0 %): the
    # control acts on the rough modes, not on bending (the vibration test checks the frequency)
    lo = spectrum(block(SHAPE, hourglass=0.0))
    hi = spectrum(block(SHAPE, hourglass=1.0))
    first = [w2[_modes(w2, smooth)[2][0]] for w2, _, smooth, _ in (lo, hi)]
    assert first[1] / first[0] - 1 < 0.02
