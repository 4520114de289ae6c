#!/usr/bin/env python3
"""The time-step limit of a sphere held by several wall contacts, against one contact's.

A sphere's translation t and spin (O = r x rotation angle) load each wall contact's springs and
dashpots through the contact point's displacement u = t + O x (-n): its normal part through k_n,
c_n = 2 beta_n sqrt(m k_n), its tangential part through k_t, c_t = 2 beta_t sqrt(m k_t) (the
stuck contact, below sliding). The rotational inertia is 2/5 m r^2. This script runs drpack's
integrator (velocity Verlet, the force from the new position and the half-step velocity) on that
linear 6-degree-of-freedom system and bisects for the largest step at which a small disturbance
does not grow, in units of the single-contact limit drpack computes (the tangential mode of one
wall contact, effective mass 2/7 m). See docs/verification.md;
tests/verification/test_damped_stability.cpp checks the engine against the corner and the tube.

Usage: time_step_modes.py [--radius 1.5e-3] [--beta 0.5]   (Table 1 wall contacts)
"""
import argparse
import math

KN, KT, DENSITY = 1.0e7, 4.0e6, 2650.0


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def matrices(normals, m, beta):
    """Stiffness and damping of the contacts on the 6 degrees of freedom (t, O)."""
    K = [[0.0] * 6 for _ in range(6)]
    C = [[0.0] * 6 for _ in range(6)]
    cn, ct = 2 * beta * math.sqrt(m * KN), 2 * beta * math.sqrt(m * KT)
    for n in normals:
        parts = []
        for i in range(6):
            e = [0.0] * 6
            e[i] = 1.0
            spin = cross(e[3:], [-x for x in n])
            u = [e[k] + spin[k] for k in range(3)]
            un = sum(u[k] * n[k] for k in range(3))
            parts.append(([u[k] - un * n[k] for k in range(3)], un))
        for i in range(6):
            for j in range(6):
                tt = sum(parts[i][0][k] * parts[j][0][k] for k in range(3))
                nn = parts[i][1] * parts[j][1]
                K[i][j] += KT * tt + KN * nn
                C[i][j] += ct * tt + cn * nn
    return K, C


def grows(normals, m, beta, dt, steps=20000):
    K, C = matrices(normals, m, beta)
    M = [m] * 3 + [0.4 * m] * 3
    x = [1e-9 * (1 + 0.37 * i) for i in range(6)]
    v = [1e-6 * (1 - 0.21 * i) for i in range(6)]
    force = lambda x, v: [-sum(K[i][j] * x[j] + C[i][j] * v[j] for j in range(6)) for i in range(6)]
    a = [f / M[i] for i, f in enumerate(force(x, v))]
    for _ in range(steps):
        vh = [v[i] + 0.5 * dt * a[i] for i in range(6)]
        x = [x[i] + dt * vh[i] for i in range(6)]
        a = [f / M[i] for i, f in enumerate(force(x, vh))]
        v = [vh[i] + 0.5 * dt * a[i] for i in range(6)]
        if max(abs(q) for q in x) > 1e-3:  # a million times the disturbance: unstable
            return True
    return False


def single_contact_limit(m, beta):
    """drpack's limit: the tangential mode of one wall contact, 2 (sqrt(1 + z^2) - z) / omega."""
    omega = math.sqrt(3.5 * KT / m)
    zeta = beta * math.sqrt(3.5)
    return 2.0 / omega * (math.sqrt(1.0 + zeta * zeta) - zeta)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--radius", type=float, default=1.5e-3, help="m (the smallest U153 spheres)")
    ap.add_argument("--beta", type=float, default=0.5, help="critical damping ratio, both directions")
    args = ap.parse_args()
    m = DENSITY * 4.0 / 3.0 * math.pi * args.radius ** 3
    unit = single_contact_limit(m, args.beta)
    cases = [
        ("one wall", [(1, 0, 0)]),
        ("edge: two side walls", [(1, 0, 0), (0, 1, 0)]),
        ("corner: two side walls and the floor", [(1, 0, 0), (0, 1, 0), (0, 0, 1)]),
        ("square tube: four side walls", [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0)]),
    ]
    print(f"single-contact limit {unit:.4g} s (radius {args.radius} m, damping ratio {args.beta})")
    print("| contacts | largest stable step / single-contact limit |")
    print("|---|---|")
    for name, normals in cases:
        lo, hi = 0.05, 1.5
        for _ in range(14):
            mid = 0.5 * (lo + hi)
            lo, hi = (lo, mid) if grows(normals, m, args.beta, mid * unit) else (mid, hi)
        print(f"| {name} | {lo:.3f} |")


if __name__ == "__main__":
    main()
