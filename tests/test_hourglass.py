"""The variational hourglass control (solver.hourglass_form: variational).

Reference: its energy, E_hg = sum over pairs 1/2 k_ij |e_ij|^2 (tlsph._hourglass_stress),
evaluated here independently in numpy from the particles' positions and deformation
gradients; the forces must be its exact negative derivative, which Ganzenmueller's pair force
is not (Ganzenmueller 2015; docs/results.md, "Where the hourglass control works"). Then the
spectrum of spectrum.py: the stabilisation must still leave no rough mode below bending.
"""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from references import STEEL
from sphrc.simulation import Simulation
from spectrum import block, odd_even, place, spectrum
from test_spectrum import SHAPE, _modes


def quarter_block(form):
    """A 5 x 3 x 3 steel block with two symmetry planes (x = 0, y = 0), as the quarter beams."""
    case = {"geometry": {"lower": [0, 0, 0], "upper": [0.05, 0.03, 0.03], "spacing": 0.01},
            "material": dict(STEEL), "time": {"end": 1e-3}, "symmetry": {"x": 0.0, "y": 0.0},
            "solver": {"hourglass_form": form, "artificial_viscosity": {"alpha": 0.0, "beta": 0.0}}}
    return Simulation(case)


def hourglass_energy(sim, u, scale):
    """E_hg of the model (each pair once from each side, with half weight), images reflected."""
    place(sim, u)
    p, pairs, E = sim.particles, sim.assembly.pairs, sim.materials.E
    planes = np.nan_to_num(np.asarray(pairs.planes, dtype=float))
    total = 0.0
    for i in range(p.n):
        for k in range(pairs.offsets[i], pairs.offsets[i + 1]):
            j, m, X = pairs.nbr[k], pairs.mirror[k], pairs.dX[k]
            flip = np.array([(m >> a) & 1 for a in range(3)], dtype=bool)
            M = np.diag(np.where(flip, -1.0, 1.0))
            xj = np.where(flip, 2 * planes - p.x[j], p.x[j])
            e = 0.5 * (p.F[i] + M @ p.F[j] @ M) @ X - (xj - p.x[i])
            kij = 0.5 * (E[i] + E[j]) * scale[i] * scale[j] * p.vol[i] * p.vol[j] * pairs.hg_weight[k]
            total += 0.25 * kij * e @ e
    return total


def hourglass_force(sim, u, scale):
    place(sim, u)
    sim.particles.P[:] = 0.0
    sim._pair_forces(scale, 0.0, 0.0)
    return sim.particles.f_hg.copy()


def derivative_error(form, samples=8, step=1e-9):
    """Largest difference between f_hg and -dE_hg/du (central differences), relative to the
    largest force, at a random displacement with random damage factors (0.25-1)."""
    sim = quarter_block(form)
    n = sim.particles.n
    rng = np.random.default_rng(7)
    u = 1e-4 * rng.standard_normal((n, 3))
    scale = rng.uniform(0.25, 1.0, n)
    f = hourglass_force(sim, u, scale)
    errors = []
    for m in rng.choice(n, samples, replace=False):
        for a in range(3):
            du = np.zeros_like(u)
            du[m, a] = step
            g = -(hourglass_energy(sim, u + du, scale) - hourglass_energy(sim, u - du, scale)) / (2 * step)
            errors.append(abs(g - f[m, a]))
    return max(errors) / np.abs(f).max()


def test_variational_hourglass_forces_are_the_derivative_of_its_energy():
    # central differences of the numpy energy against the kernels' forces, symmetry images and
    # damage factors included: within 1e-6 of the largest force (measured 1.9e-9, the
    # differences' rounding at a 1e-9 m step)
    assert derivative_error("variational") < 1e-6


def test_ganzenmueller_forces_are_not_the_derivative_of_that_energy():
    # the negative control: the default form's forces differ from -dE_hg/du by 62 % of the
    # largest force (its force acts along x_ij on a projected error, not through F), so the
    # test above can tell the two apart
    assert derivative_error("ganzenmueller") > 0.05


def test_a_quadratic_displacement_field_costs_no_hourglass_energy():
    # the quadratic weights make F exact for a quadratic field at every particle (free
    # surfaces and symmetry images included), so 1/2 (F_i + F_j) X_ij = x_ij and the control
    # exerts no force: bending is left to the stress. The field is symmetric about both planes
    # (u_x odd in x, u_y odd in y); bound 1e-9 of the force of a random field of the same size
    # (measured 7e-14)
    sim = quarter_block("variational")
    X, ones = sim.particles.X, np.ones(sim.particles.n)
    u = 1e-2 * np.stack([X[:, 0] * X[:, 2], X[:, 1] * X[:, 2], -0.5 * X[:, 0] ** 2 - 0.3 * X[:, 1] ** 2], axis=1)
    f = hourglass_force(sim, u, ones)
    noise = np.abs(u).max() * np.random.default_rng(1).standard_normal(X.shape)
    assert np.abs(f).max() < 1e-9 * np.abs(hourglass_force(sim, noise, ones)).max()


@pytest.fixture(scope="module")
def variational_spectrum():
    return spectrum(block(SHAPE, hourglass=1.0, form="variational")), block(SHAPE).particles


def test_variational_control_leaves_no_rough_mode_below_bending(variational_spectrum):
    # as test_spectrum.py for the default form: the softest deformation mode is smooth, every
    # rough mode at least 4 times stiffer in w^2 (measured 7.5; the default form 5.2), and the
    # odd-even pattern at least 20 times (measured 127; the default 97)
    (w2, _, smooth, K), particles = variational_spectrum
    nonrigid, rough, sm = _modes(w2, smooth)
    assert nonrigid.size == w2.size - 6
    assert nonrigid[0] == sm[0]
    assert w2[rough[0]] > 4.0 * w2[sm[0]]
    u = odd_even(particles.X, particles.spacing)
    assert u @ K @ u > 20.0 * w2[sm[0]]


def test_variational_control_stiffens_bending_little(variational_spectrum):
    # the first bending w^2 rises by 2.4 % over no control (the default form: 1.0 %). The
    # bound, 3 %, was set after that measurement, not from a reference (test_spectrum.py has
    # 2 %): the variational form penalises the whole error vector, not its projection on x_ij,
    # so the residual of a bending mode that is not exactly quadratic costs more. The reference
    # check is test_vibration.py's: the beam's frequency against Timoshenko with this form
    (w2, _, smooth, _), _ = variational_spectrum
    lo, _, lo_smooth, _ = spectrum(block(SHAPE, hourglass=0.0))
    bend = w2[_modes(w2, smooth)[2][0]]
    bare = lo[_modes(lo, lo_smooth)[2][0]]
    assert_allclose(bend / bare, 1.0, atol=0.03)
