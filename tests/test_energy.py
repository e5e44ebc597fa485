"""Energy conservation and stability in tension over long elastic vibrations."""

import numpy as np
import pytest

from conftest import beam_case, excite_first_mode
from references import STEEL, timoshenko_free_free_frequency
from sphrc.simulation import InstabilityError, Simulation


@pytest.fixture(scope="module")
def long_vibration():
    # 20 periods of the first free-free mode at 2 m/s peak mid-span speed, n = 4, L/d = 6
    d, ratio = 0.02, 6
    T = 1 / timoshenko_free_free_frequency(STEEL["youngs_modulus"], STEEL["poisson_ratio"],
                                           STEEL["density"], d, d, ratio * d)
    case, L, speed = beam_case(4, ratio, d, end_periods=20, period=T, speed=2.0, output_per_period=20)
    sim = Simulation(case)
    excite_first_mode(sim, L, speed)
    ds = sim.run(progress=False).to_dataset()
    return ds, case["geometry"]["spacing"], T


def test_energy_conserved_over_ten_periods(long_vibration):
    # reference: an undamped elastic vibration conserves E_kin + E_int. Tolerance 2 % of the
    # initial energy (acceptance); the variational force conserves it to O(dt^2).
    ds, dx, T = long_vibration
    first10 = ds.sel(time=slice(0, 10 * T))
    e0 = float(first10.kinetic_energy[0])
    total = first10.kinetic_energy + first10.internal_energy
    assert float(np.abs(total - e0).max()) < 0.02 * e0
    assert float(np.abs(first10.energy_error).max()) < 0.02 * e0
    # regression bounds beside the acceptance: measured 0.68 % drift (the hourglass control's
    # work is outside E_kin + E_int) and a balance error of 6.9e-4
    assert float(np.abs(total - e0).max()) < 0.01 * e0
    assert float(np.abs(first10.energy_error).max()) < 1.5e-3 * e0
    # the energy really moves between kinetic and strain energy
    assert float(first10.internal_energy.max()) > 0.9 * e0


def test_no_clumping_in_tension(long_vibration):
    # acceptance: a beam bent for 20 periods keeps every neighbour distance above 0.5 dx
    ds, dx, T = long_vibration
    assert float(ds.time[-1]) >= 20 * T * (1 - 1e-9)
    # the beam is in real tension: over 100 MPa principal tensile stress
    assert float(ds.max_principal_stress.max()) > 100e6
    assert float(ds.min_pair_distance.min()) > 0.5 * dx



def test_the_viscous_work_of_the_particles_adds_up_to_the_recorded_viscous_work():
    # the per-particle map (output field particle_viscous_work: half of each viscous pair force's
    # power to each of its particles) sums to the history's viscous_work within 1 %: the map
    # takes the power at each force evaluation, the energy balance the trapezoid of the step's
    # two (measured 0.2 %); no particle's value is > 0. Two periods of the vibration above with the paper's viscosity
    # (alpha = 1, beta = 2), which dissipates there
    d, ratio = 0.02, 6
    T = 1 / timoshenko_free_free_frequency(STEEL["youngs_modulus"], STEEL["poisson_ratio"],
                                           STEEL["density"], d, d, ratio * d)
    case, L, speed = beam_case(4, ratio, d, end_periods=2, period=T, speed=2.0, output_per_period=4)
    case["solver"]["artificial_viscosity"] = {"alpha": 1.0, "beta": 2.0}
    sim = Simulation(case)
    excite_first_mode(sim, L, speed)
    sim.run(progress=False)
    ds = sim.to_dataset()
    total = float(ds.viscous_work[-1])
    assert total < 0.0
    np.testing.assert_allclose(float(ds.particle_viscous_work.sum()), total, rtol=0.01)
    # each particle holds half of its pairs' work, and a viscous pair force never does positive work
    assert float(ds.particle_viscous_work.max()) <= 0.0


def _vibration_with_hourglass_pattern(amplitude, **solver):
    """Two periods of the first free-free mode (0.1 m/s), the particles displaced by an odd-even
    pattern amplitude (-1)^(i+j+k) along z before the start."""
    d, ratio = 0.02, 6
    T = 1 / timoshenko_free_free_frequency(STEEL["youngs_modulus"], STEEL["poisson_ratio"],
                                           STEEL["density"], d, d, ratio * d)
    case, L, speed = beam_case(4, ratio, d, end_periods=2, period=T, speed=0.1, output_per_period=10)
    case["solver"].update(solver)
    sim = Simulation(case)
    excite_first_mode(sim, L, speed)
    idx = np.rint((sim.particles.X - sim.particles.X.min(axis=0)) / case["geometry"]["spacing"]).astype(int)
    sim.particles.x[:, 2] += amplitude * (-1.0) ** idx.sum(axis=1)
    return sim


@pytest.mark.parametrize("form", ["ganzenmueller", "variational"])
def test_hourglass_forces_that_feed_the_motion_stop_the_run(form):
    # reference: forces derived from an energy 1/2 k |e|^2 that is zero at the start can only
    # take energy in, so their net work on the particles stays <= 0 (the free vibration: never
    # above 0 with either form, down to -0.7 / -0.9 % of the energy supplied). Here an
    # odd-even pattern (a zero-energy mode of the nodal integration, which only the hourglass
    # springs see) holds energy that was not supplied as motion; releasing it is the control
    # feeding the motion, and past solver.hourglass_release_limit (0.1 of the supplied energy)
    # the run stops as unstable, naming the step and a particle, and keeps its history.
    sim = _vibration_with_hourglass_pattern(0.0, hourglass_form=form)
    ds = sim.run(progress=False).to_dataset()
    supplied, end = float(ds.kinetic_energy[0]), float(ds.time[-1])
    assert float(ds.hourglass_work.max()) <= 1e-6 * supplied
    # a pattern of 0.002 % of dx releases less than the limit (measured 0.3 / 2.7 % of the
    # supplied energy): the run goes on to its end; ten times that stops it
    ds = _vibration_with_hourglass_pattern(1e-7, hourglass_form=form).run(progress=False).to_dataset()
    assert 0 < float(ds.hourglass_work.max()) < 0.1 * supplied
    assert float(ds.time[-1]) == pytest.approx(end)
    sim = _vibration_with_hourglass_pattern(1e-6, hourglass_form=form)  # 0.02 % of dx
    with pytest.raises(InstabilityError, match="hourglass forces have done") as err:
        sim.run(progress=False)
    assert "unstable at step" in str(err.value) and "particle" in str(err.value)
    assert sim.work["hourglass_work"] > 0.1 * supplied
    assert 0 < err.value.time < float(ds.time[-1])
    assert len(sim.history.time) >= 1  # what it computed up to the stop is kept
