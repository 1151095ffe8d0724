#!/usr/bin/env python3
"""Estimates the ETS-MARSE link inertia tensors that seed 001 Table 3 does not give.

Each link with mass is modelled as a uniform solid cylinder of the Table 3 mass, centred on the
Table 3 centre of mass, its axis along the limb direction in that link's frame, with the length of
the limb segment it spans and a radius that encloses the cuff and the aluminium frame. The frame
runs beside the limb, not around it, so its principal axes are not the link axes: the cylinder is
tilted by TILT_DEG about the link's first transverse axis. That tilt is what produces the products
of inertia the papers' nominal model drops (seed 000 §IV keeps only Ixx, Iyy, Izz).

Prints the YAML inertia rows for config/robots/ets-marse.yaml. Standard library only.
"""
import math

TILT_DEG = 10.0

# link: (mass kg, axis index, length m, radius m) — axis 0 = x, 1 = y, 2 = z of the link frame.
LINKS = {
    1: (3.475, 2, 0.145, 0.060),  # shoulder housing, spans d_s along z1
    2: (3.737, 1, 0.250, 0.060),  # upper-arm frame, spans d_e along -y2
    4: (2.066, 1, 0.267, 0.050),  # forearm frame, spans d_w along -y4
    6: (0.779, 0, 0.120, 0.040),  # wrist mechanism, along the hand axis x6
    7: (0.496, 0, 0.100, 0.040),  # hand cuff and handle, along x7
}


def cylinder(mass, axis, length, radius):
    axial = 0.5 * mass * radius ** 2
    transverse = mass * (3 * radius ** 2 + length ** 2) / 12.0
    inertia = [[transverse if i == j else 0.0 for j in range(3)] for i in range(3)]
    inertia[axis][axis] = axial
    return inertia


def rotation(axis, angle):
    c, s = math.cos(angle), math.sin(angle)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    r = [[1.0 if a == b else 0.0 for b in range(3)] for a in range(3)]
    r[i][i], r[i][j], r[j][i], r[j][j] = c, -s, s, c
    return r


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


for link, (mass, axis, length, radius) in LINKS.items():
    tilt_axis = (axis + 1) % 3  # first transverse axis
    r = rotation(tilt_axis, math.radians(TILT_DEG))
    inertia = matmul(matmul(r, cylinder(mass, axis, length, radius)), transpose(r))
    xx, yy, zz = inertia[0][0], inertia[1][1], inertia[2][2]
    xy, xz, yz = inertia[0][1], inertia[0][2], inertia[1][2]
    print(f"link {link}: inertia_kgm2: [{xx:.6f}, {yy:.6f}, {zz:.6f}, {xy:.6f}, {xz:.6f}, {yz:.6f}]")
