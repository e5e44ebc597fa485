"""Penalty contact between a body's contact points and rigid bodies (planes, cylinders, spheres).

A contact point of radius r_p (a particle, r_p = dx / 2, or a face quadrature point, r_p = 0:
``contact_points``) penetrating a rigid surface by d > 0 (plane: d = r_p - (x - p) . n;
sphere or cylinder of radius R: d = R + r_p - distance to the centre or axis) receives the
normal force f = k_q d n with the point's stiffness k_q (a contact pressure kappa E d / dx on
its area; kappa: ``solver.contact_stiffness``). The normal force is conservative; its work is
recorded so the energy balance stays closed.
"""

import numpy as np
from numba import prange

from .jit import kernel


@kernel(parallel=True)
def _plane_contact(x, stiffness, rp, point, normal, f_contact):
    """Add the force of one rigid plane to f_contact; return the total force on the points."""
    n = x.shape[0]
    fx = 0.0
    fy = 0.0
    fz = 0.0
    for i in prange(n):
        gap = (x[i, 0] - point[0]) * normal[0] + (x[i, 1] - point[1]) * normal[1] \
            + (x[i, 2] - point[2]) * normal[2]
        d = rp - gap
        if d > 0.0:
            f = stiffness[i] * d
            f_contact[i, 0] += f * normal[0]
            f_contact[i, 1] += f * normal[1]
            f_contact[i, 2] += f * normal[2]
            fx += f * normal[0]
            fy += f * normal[1]
            fz += f * normal[2]
    return fx, fy, fz


@kernel(parallel=True)
def _round_contact(x, v, stiffness, rp, point, axis, radius, rim, mu, v_slip, f_contact):
    """Penalty contact with a rigid cylinder (axis through ``point`` along the unit ``axis``)
    or, with ``axis`` = 0, a sphere centred at ``point``; regularised Coulomb friction
    |f_t| = mu f_n tanh(|v_t| / v_slip) against the particle's sliding velocity (a fixed
    body). A sphere with ``rim`` < ``radius`` is the spherical cap of a vertical cylinder of
    radius ``rim`` (a striker's rounded end): where the nearest point of the sphere would lie
    outside the cap, the nearest point is on the cap's rim circle. Returns the total force on
    the points."""
    n = x.shape[0]
    rim_depth = np.sqrt(max(radius * radius - rim * rim, 0.0))
    fx = 0.0
    fy = 0.0
    fz = 0.0
    for i in prange(n):
        d0 = x[i, 0] - point[0]
        d1 = x[i, 1] - point[1]
        d2 = x[i, 2] - point[2]
        s = d0 * axis[0] + d1 * axis[1] + d2 * axis[2]
        d0 -= s * axis[0]
        d1 -= s * axis[1]
        d2 -= s * axis[2]
        r = np.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
        pen = radius + rp - r
        lateral = np.sqrt(d0 * d0 + d1 * d1)
        if rim < radius and radius * lateral > rim * r:  # beyond the cap: distance to its rim
            d0 -= rim * d0 / lateral
            d1 -= rim * d1 / lateral
            d2 += rim_depth
            r = np.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
            pen = rp - r
        if pen > 0.0 and r > 0.0:
            fn = stiffness[i] * pen
            n0, n1, n2 = d0 / r, d1 / r, d2 / r
            g0, g1, g2 = fn * n0, fn * n1, fn * n2
            if mu > 0.0:
                vn = v[i, 0] * n0 + v[i, 1] * n1 + v[i, 2] * n2
                t0, t1, t2 = v[i, 0] - vn * n0, v[i, 1] - vn * n1, v[i, 2] - vn * n2
                vt = np.sqrt(t0 * t0 + t1 * t1 + t2 * t2)
                if vt > 0.0:
                    ft = mu * fn * np.tanh(vt / v_slip) / vt
                    g0 -= ft * t0
                    g1 -= ft * t1
                    g2 -= ft * t2
            f_contact[i, 0] += g0
            f_contact[i, 1] += g1
            f_contact[i, 2] += g2
            fx += g0
            fy += g1
            fz += g2
    return fx, fy, fz


class RigidPlane:
    """A fixed rigid plane (point, outward normal towards the body)."""

    moving = False

    def __init__(self, name, point, normal):
        self.name = name
        self.point = np.asarray(point, float)
        self.normal = np.asarray(normal, float) / np.linalg.norm(normal)

    def contact(self, x, v, stiffness, rp, f):
        """Add its force on the contact points (positions x, velocities v) to f; return the total."""
        return np.array(_plane_contact(x, stiffness, rp, self.point, self.normal, f))


class RigidCylinder:
    """A fixed rigid cylinder (a support roller) with optional friction."""

    moving = False

    def __init__(self, name, point, axis, radius, friction=0.0, slip_velocity=1e-3):
        self.name = name
        self.point = np.asarray(point, float)
        self.axis = np.asarray(axis, float) / np.linalg.norm(axis)
        self.radius, self.friction, self.slip_velocity = float(radius), float(friction), float(slip_velocity)

    def contact(self, x, v, stiffness, rp, f):
        return np.array(_round_contact(x, v, stiffness, rp, self.point, self.axis, self.radius, np.inf,
                                       self.friction, self.slip_velocity, f))


class RigidSphere:
    """A moving rigid body whose contact surface is a sphere (the striker's hemispherical tip)
    or, with ``rim`` below ``radius``, the spherical cap of a vertical cylinder of radius
    ``rim``; it moves under gravity and the reaction of the contact forces, or, if
    ``kinematic``, at its constant initial velocity (displacement control)."""

    moving = True

    def __init__(self, name, center, radius, mass, velocity, kinematic=False, rim=np.inf):
        self.name = name
        self.kinematic = bool(kinematic)
        self.center = np.asarray(center, float)
        self.radius, self.mass, self.rim = float(radius), float(mass), float(rim)
        self.velocity = np.asarray(velocity, float)
        self.start = self.center.copy()

    def contact(self, x, v, stiffness, rp, f):
        return np.array(_round_contact(x, v, stiffness, rp, self.center, np.zeros(3),
                                       self.radius, self.rim, 0.0, 1.0, f))
