"""Penalty contact between particles and rigid planes.

A particle of radius r_p = dx / 2 penetrating a rigid plane (point p, outward unit normal n)
by d = r_p - (x - p) . n > 0 receives the force f = k d n with k = kappa E_i dx, i.e. a contact
pressure kappa E d / dx on the particle's face area dx^2 (kappa: ``solver.contact_stiffness``).
The force is conservative; its work is recorded so the energy balance stays closed.
"""

import numpy as np
from numba import njit, prange


@njit(cache=True, parallel=True)
def _plane_contact(x, E, spacing, point, normal, kappa, f_contact):
    """Add the force of one rigid plane to f_contact; return the total force on the particles."""
    n = x.shape[0]
    rp = 0.5 * spacing
    fx = 0.0
    fy = 0.0
    fz = 0.0
    for i in prange(n):
        gap = (x[i, 0] - point[0]) * normal[0] + (x[i, 1] - point[1]) * normal[1] \
            + (x[i, 2] - point[2]) * normal[2]
        d = rp - gap
        if d > 0.0:
            f = kappa * E[i] * spacing * d
            f_contact[i, 0] += f * normal[0]
            f_contact[i, 1] += f * normal[1]
            f_contact[i, 2] += f * normal[2]
            fx += f * normal[0]
            fy += f * normal[1]
            fz += f * normal[2]
    return fx, fy, fz


def plane_contact(particles, elastic_E, point, normal, kappa):
    """Accumulate one plane's contact force into ``particles.f_contact``; returns (3,) total, N."""
    return np.array(_plane_contact(particles.x, elastic_E, particles.spacing,
                                   np.asarray(point, float), np.asarray(normal, float),
                                   float(kappa), particles.f_contact))
