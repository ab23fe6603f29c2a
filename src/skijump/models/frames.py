"""Rotations and frame utilities shared by every model.

Convention: Euler angles (roll phi, pitch theta, yaw psi) in the aerospace z-y-x order; the matrix
``R_IS = Rz(psi) @ Ry(theta) @ Rx(phi)`` takes components in the rotated frame S to the reference
frame I (the paper's [T]_IS). Pitch positive nose (bow) up, roll positive starboard down.
Angular velocity in the rotated frame from Euler rates: ``omega = E(phi, theta) @ euler_rate``.

:func:`euler_to_matrix`, :func:`euler_rates_matrix` and :func:`euler_rates_matrix_dot` are compiled
(:mod:`skijump.compiled`) and take scalars: the carrier's motion and the nodes rebuilding it from a
message call the same code, so both give the same bits.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from skijump.compiled import kernel

Vec = NDArray[np.float64]


def rot_x(a: float) -> Vec:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


@kernel
def rot_y(a: float) -> Vec:
    c, s = math.cos(a), math.sin(a)
    R = np.zeros((3, 3))
    R[0, 0], R[0, 2], R[1, 1], R[2, 0], R[2, 2] = c, s, 1.0, -s, c
    return R


def rot_z(a: float) -> Vec:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


@kernel
def euler_to_matrix(phi: float, theta: float, psi: float) -> Vec:
    """``R`` taking rotated-frame components to reference-frame components (z-y-x Euler)."""
    cf, sf = math.cos(phi), math.sin(phi)
    ct, st = math.cos(theta), math.sin(theta)
    cp, sp = math.cos(psi), math.sin(psi)
    R = np.empty((3, 3))
    R[0, 0], R[0, 1], R[0, 2] = ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp
    R[1, 0], R[1, 1], R[1, 2] = ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp
    R[2, 0], R[2, 1], R[2, 2] = -st, sf * ct, cf * ct
    return R


def matrix_to_euler(R: Vec) -> Vec:
    """Inverse of :func:`euler_to_matrix` (roll, pitch, yaw) for |pitch| < 90 deg."""
    theta = -np.arcsin(np.clip(R[2, 0], -1.0, 1.0))
    phi = np.arctan2(R[2, 1], R[2, 2])
    psi = np.arctan2(R[1, 0], R[0, 0])
    return np.array([phi, theta, psi])


@kernel
def euler_rates_matrix(phi: float, theta: float) -> Vec:
    """``E`` with ``omega_body = E @ [phi_dot, theta_dot, psi_dot]``."""
    cf, sf = math.cos(phi), math.sin(phi)
    ct, st = math.cos(theta), math.sin(theta)
    E = np.zeros((3, 3))
    E[0, 0], E[0, 2] = 1.0, -st
    E[1, 1], E[1, 2] = cf, sf * ct
    E[2, 1], E[2, 2] = -sf, cf * ct
    return E


@kernel
def euler_rates_matrix_dot(phi: float, theta: float, phi_dot: float, theta_dot: float) -> Vec:
    """Time derivative of :func:`euler_rates_matrix` (for analytic angular acceleration)."""
    cf, sf = math.cos(phi), math.sin(phi)
    ct, st = math.cos(theta), math.sin(theta)
    E = np.zeros((3, 3))
    E[0, 2] = -ct * theta_dot
    E[1, 1], E[1, 2] = -sf * phi_dot, cf * ct * phi_dot - sf * st * theta_dot
    E[2, 1], E[2, 2] = -cf * phi_dot, -sf * ct * phi_dot - cf * st * theta_dot
    return E


def skew(v: Vec) -> Vec:
    """Skew-symmetric matrix ``[v]x`` with ``skew(a) @ b == cross(a, b)``."""
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


@kernel
def matrix_to_quat(R: Vec) -> Vec:
    """Unit quaternion ``(w, x, y, z)``, w >= 0, of the rotation matrix ``R`` (Shepperd's method).

    Same convention as :func:`quat_to_matrix`: ``R`` takes rotated-frame components to reference-frame
    components.
    """
    m = R
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    k, best = 0, tr
    for i in range(3):
        if m[i, i] > best:
            k, best = i + 1, m[i, i]
    q = np.empty(4)
    if k == 0:
        w = 0.5 * math.sqrt(1.0 + tr)
        q[0], q[1], q[2], q[3] = w, (m[2, 1] - m[1, 2]) / (4 * w), (m[0, 2] - m[2, 0]) / (4 * w), (m[1, 0] - m[0, 1]) / (4 * w)
    elif k == 1:
        x = 0.5 * math.sqrt(1.0 + 2 * m[0, 0] - tr)
        q[0], q[1], q[2], q[3] = (m[2, 1] - m[1, 2]) / (4 * x), x, (m[0, 1] + m[1, 0]) / (4 * x), (m[0, 2] + m[2, 0]) / (4 * x)
    elif k == 2:
        y = 0.5 * math.sqrt(1.0 + 2 * m[1, 1] - tr)
        q[0], q[1], q[2], q[3] = (m[0, 2] - m[2, 0]) / (4 * y), (m[0, 1] + m[1, 0]) / (4 * y), y, (m[1, 2] + m[2, 1]) / (4 * y)
    else:
        z = 0.5 * math.sqrt(1.0 + 2 * m[2, 2] - tr)
        q[0], q[1], q[2], q[3] = (m[1, 0] - m[0, 1]) / (4 * z), (m[0, 2] + m[2, 0]) / (4 * z), (m[1, 2] + m[2, 1]) / (4 * z), z
    q = q / math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    return -q if q[0] < 0 else q


def euler_quaternion(phi: float, theta: float, psi: float) -> tuple[float, float, float, float]:
    """(x, y, z, w), w >= 0, of the rotation ``Rz(psi) Ry(theta) Rx(phi)`` (z-y-x Euler angles, rad):
    the product of the three half-angle quaternions, in plain floats (the messages of a step need
    three: numpy's per-call cost is most of a small rotation's). Equal, to rounding, to
    :func:`matrix_to_quat` of :func:`euler_to_matrix`."""
    cf, sf = math.cos(0.5 * phi), math.sin(0.5 * phi)
    ct, st = math.cos(0.5 * theta), math.sin(0.5 * theta)
    cp, sp = math.cos(0.5 * psi), math.sin(0.5 * psi)
    q = (sf * ct * cp - cf * st * sp, cf * st * cp + sf * ct * sp, cf * ct * sp - sf * st * cp, cf * ct * cp + sf * st * sp)
    return q if q[3] >= 0.0 else (-q[0], -q[1], -q[2], -q[3])


@kernel
def quat_rows(q0: float, q1: float, q2: float, q3: float) -> tuple[float, ...]:
    """Rotation matrix (row-major, 9 values) of the quaternion (w, x, y, z), taken as unit."""
    return (1.0 - 2.0 * (q2 * q2 + q3 * q3), 2.0 * (q1 * q2 - q0 * q3), 2.0 * (q1 * q3 + q0 * q2),
            2.0 * (q1 * q2 + q0 * q3), 1.0 - 2.0 * (q1 * q1 + q3 * q3), 2.0 * (q2 * q3 - q0 * q1),
            2.0 * (q1 * q3 - q0 * q2), 2.0 * (q2 * q3 + q0 * q1), 1.0 - 2.0 * (q1 * q1 + q2 * q2))


def quat_to_matrix(q: Vec) -> Vec:
    """Rotation matrix of the unit quaternion ``(w, x, y, z)`` (rotated-frame to reference-frame)."""
    w, x, y, z = (float(v) for v in np.asarray(q, dtype=float) / np.linalg.norm(q))
    return np.array(quat_rows(w, x, y, z)).reshape(3, 3)
