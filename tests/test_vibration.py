"""First bending frequency of a free-free elastic beam against Timoshenko beam theory."""

import pytest

from conftest import beam_case, excite_first_mode, relative_midspan_deflection
from references import STEEL, timoshenko_free_free_frequency, zero_crossings
from sphrc.simulation import Simulation

pytestmark = pytest.mark.slow  # beam vibration runs over several periods


def measured_frequency(n, hourglass_form="ganzenmueller"):
    d, ratio = 0.02, 10
    f_ref = timoshenko_free_free_frequency(STEEL["youngs_modulus"], STEEL["poisson_ratio"],
                                           STEEL["density"], d, d, ratio * d)
    case, L, speed = beam_case(n, ratio, d, end_periods=1.6, period=1 / f_ref)
    case["solver"]["hourglass_form"] = hourglass_form
    sim = Simulation(case)
    excite_first_mode(sim, L, speed)
    ds = sim.run(progress=False).to_dataset()
    zc = zero_crossings(ds.time.values, relative_midspan_deflection(ds))
    zc = zc[zc > 0.1 / f_ref]  # the deflection starts at zero
    return 1.0 / (zc[2] - zc[0]), f_ref


@pytest.fixture(scope="module")
def frequencies():
    return {n: measured_frequency(n) for n in (4, 6)}


def test_first_bending_frequency_two_resolutions(frequencies):
    # reference: Timoshenko free-free beam, L/d = 10 (1-D FE, converged to 1e-5). Free ends
    # avoid any doubt about where a clamp sits. Tolerance 5 % (acceptance). The expected SPH
    # error is the particle (midpoint) integration of the bending stiffness, sum z_k^2 dx =
    # I (1 - 1/n^2), i.e. f / f_ref ~ sqrt(1 - 1/n^2): -3.2 % at n = 4, -1.4 % at n = 6.
    for n, (f, f_ref) in frequencies.items():
        assert abs(f / f_ref - 1) < 0.05, f"n={n}: f = {f:.1f} Hz vs Timoshenko {f_ref:.1f} Hz"


def test_frequency_error_decreases_with_resolution(frequencies):
    err = {n: abs(f / f_ref - 1) for n, (f, f_ref) in frequencies.items()}
    assert err[6] < err[4]
    # and it converges at second order: err * n^2 stays within a factor 1.5 (expected ~1/2)
    assert 1 / 1.5 < (err[6] * 36) / (err[4] * 16) < 1.5


def test_variational_hourglass_form_keeps_the_bending_frequency(frequencies):
    # the same reference and tolerance with solver.hourglass_form: variational at n = 6
    # (measured -1.55 %, the default form -1.52 %). Its stiffening of the block's first bending
    # w^2 by 2.4 % (test_hourglass.py) bounds the frequency change against the default form by
    # half of that, 1.2 % (measured -0.03 %)
    f, f_ref = measured_frequency(6, "variational")
    f_default, _ = frequencies[6]
    assert abs(f / f_ref - 1) < 0.05, f"f = {f:.1f} Hz vs Timoshenko {f_ref:.1f} Hz"
    assert abs(f / f_default - 1) < 0.012
