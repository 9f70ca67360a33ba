"""Critical time step of bonded 2D disc assemblies: ESyS thesis-order BrittleBeam bonds vs
"YADE-style" unscaled bonds (kn = kr_bend = pi E, ks = pi G), by linear stability analysis.

Why ESyS runs the thesis's dt = 0.04 stably while our YADE bonds with the unscaled 2D constants
need a far smaller step (docs/esys_interactions.md, "time step").

Method: the stiffness matrix K (x, y, theta of every disc) of the bond law linearised about the
unstressed packing (numerical Jacobian of the force/torque law), the mass matrix M
(m, m, I per disc); the largest eigenvalue w^2 of M^-1 K gives the symplectic-Euler stability
limit dt_c = 2 / w_max (leapfrog/symplectic Euler on an undamped linear system).

Models:
  esys : the closed-form 2D CRotBondedInteraction law (docs/esys_brittle_beam.md section 6) with
         thesis-order constants (kr = pi E d0/4, ks = pi G d0/4, kb = pi E d0^3/64, moment 0.5 kb
         dth), and ESyS's readGeometry mass m = pi r^2 rho, inertia I = 0.4 m r^2;
  esys_disc_inertia : the same with I = 0.5 m r^2;
  yade : kn = pi E, ks = pi G, bending kr = pi E (moment kr dth, no 0.5), shear displacement at
         the contact point (dy - r1 th1 - r2 th2), torque lever r_i; disc mass and
         I = 0.5 m r^2 (yade_scripts.materials.set_disc_mass).

Also: the quasi-viscous matrix of the ductile script (NRotElastic k/(r1 + r2) with k = 1 and
LinearDashpot alpha (r1 + r2)/d with alpha = 0.1, once or doubled by the tag masks) on a hexagonal
cluster of r = 0.2 discs, linearised; its limit is the largest dt whose symplectic-Euler
amplification matrix has spectral radius <= 1 (+1e-5 for the rigid-body modes).

Run: python3 benchmarks/esys/critical_dt.py   (numpy only; no ESyS, no YADE; on a loaded machine
set OMP_NUM_THREADS=1, the eigenvalue loops are small)
"""
import math

import numpy as np

E, NU, RHO = 1.0, 0.3, 1.0
G = E / (2 * (1 + NU))


def forces(model, pos, th, rad, bonds, consts):
    f = np.zeros((len(rad), 3))
    for (i, j), (a0, kc) in zip(bonds, consts, strict=False):
        dx = pos[j] - pos[i]
        d = math.hypot(*dx)
        n = dx / d
        t = np.array([-n[1], n[0]])
        r0 = rad[i] + rad[j]
        dal = math.atan2(dx[1], dx[0]) - a0
        if model.startswith("esys"):
            kr, ks, kb = kc
            fn = kr * (d - r0)
            fs = ks * r0 * (dal - 0.5 * (th[i] + th[j]))
            mb = 0.5 * kb * (th[j] - th[i])
            ti = mb + rad[i] / r0 * d * fs
            tj = -mb + rad[j] / r0 * d * fs
        else:
            kn, ks, kb = kc
            fn = kn * (d - r0)
            us = d * dal - rad[i] * th[i] - rad[j] * th[j]
            fs = ks * us
            mb = kb * (th[j] - th[i])
            ti = mb + rad[i] * fs
            tj = -mb + rad[j] * fs
        fi = fn * n + fs * t
        f[i, :2] += fi
        f[j, :2] -= fi
        f[i, 2] += ti
        f[j, 2] += tj
    return f


def critical_dt(model, pos, rad, bonds):
    consts = []
    for i, j in bonds:
        d0 = np.linalg.norm(pos[j] - pos[i])
        a0 = math.atan2(*(pos[j] - pos[i])[::-1])
        if model.startswith("esys"):
            kc = (math.pi * E * d0 / 4, math.pi * G * d0 / 4, math.pi * E * d0 ** 3 / 64)
        else:
            kc = (math.pi * E, math.pi * G, math.pi * E)
        consts.append((a0, kc))
    n = len(rad)
    h = 1e-7
    K = np.zeros((3 * n, 3 * n))
    th0 = np.zeros(n)
    for c in range(3 * n):
        p, t = pos.copy(), th0.copy()
        if c % 3 < 2:
            p[c // 3, c % 3] += h
        else:
            t[c // 3] += h
        fp = forces(model, p, t, rad, bonds, consts).ravel()
        p, t = pos.copy(), th0.copy()
        if c % 3 < 2:
            p[c // 3, c % 3] -= h
        else:
            t[c // 3] -= h
        fm = forces(model, p, t, rad, bonds, consts).ravel()
        K[:, c] = -(fp - fm) / (2 * h)
    m = math.pi * rad ** 2 * RHO
    inert = (0.4 if model == "esys" else 0.5) * m * rad ** 2
    minv = np.ravel(np.column_stack([1 / m, 1 / m, 1 / inert]))
    w2 = np.linalg.eigvals(minv[:, None] * K)
    wmax = math.sqrt(max(w2.real.max(), 0.0))
    return 2.0 / wmax


def hex_cluster(r, rings):
    pts = []
    for a in range(-rings, rings + 1):
        for b in range(-rings, rings + 1):
            if abs(a + b) <= rings:
                pts.append((2 * r * (a + 0.5 * b), 2 * r * b * math.sqrt(3) / 2))
    pos = np.array(pts)
    rad = np.full(len(pos), r)
    bonds = [(i, j) for i in range(len(pos)) for j in range(i + 1, len(pos))
             if np.linalg.norm(pos[i] - pos[j]) < 2 * r * 1.001]
    return pos, rad, bonds


def small_in_large(rs, rl):
    """A small disc bonded to 4 large discs around it (which are bonded to each other where they
    touch): the stiffest small-disc environment of a 0.2-1.0 packing."""
    s = rs + rl
    pos = [(0.0, 0.0)] + [(s * math.cos(a), s * math.sin(a)) for a in np.arange(4) * math.pi / 2]
    pos = np.array(pos)
    rad = np.array([rs] + [rl] * 4)
    bonds = [(0, k) for k in range(1, 5)]
    return pos, rad, bonds


def matrix_critical_dt(r=0.2, factor=1.0, k=1.0, alpha=0.1):
    pos, rad, bonds = hex_cluster(r, 3)
    n = len(rad)
    K = np.zeros((2 * n, 2 * n))
    Cm = np.zeros((2 * n, 2 * n))
    for i, j in bonds:
        dvec = pos[j] - pos[i]
        d = np.linalg.norm(dvec)
        nn = dvec / d
        s = rad[i] + rad[j]
        kk = factor * k / s * np.outer(nn, nn)
        cc = factor * alpha * s / d * np.eye(2)   # full relative velocity of the centres
        for a, b, sg in ((i, i, 1), (j, j, 1), (i, j, -1), (j, i, -1)):
            K[2 * a:2 * a + 2, 2 * b:2 * b + 2] += sg * kk
            Cm[2 * a:2 * a + 2, 2 * b:2 * b + 2] += sg * cc
    minv = np.repeat(1.0 / (math.pi * rad ** 2 * RHO), 2)[:, None]
    eye = np.eye(2 * n)

    def radius(dt):
        avv = eye - dt * minv * Cm
        avx = -dt * minv * K
        amp = np.block([[eye + dt * avx, dt * avv], [avx, avv]])
        return max(abs(np.linalg.eigvals(amp)))

    lo, hi = 1e-4, 2.0
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if radius(mid) <= 1 + 1e-5 else (lo, mid)
    return lo


def main():
    cases = {
        "pair r=0.2/0.2": (np.array([[0, 0], [0.4, 0]], float), np.array([0.2, 0.2]), [(0, 1)]),
        "pair r=0.2/1.0": (np.array([[0, 0], [1.2, 0]], float), np.array([0.2, 1.0]), [(0, 1)]),
        "hex cluster r=0.2 (37 discs)": hex_cluster(0.2, 3),
        "r=0.2 bonded to 4 r=1.0": small_in_large(0.2, 1.0),
        "hex cluster r=1.0 (37 discs)": hex_cluster(1.0, 3),
    }
    print("| assembly | ESyS thesis order (I = 0.4 m r^2) | same, I = 0.5 m r^2 | "
          "YADE-style unscaled pi E (I = 0.5 m r^2) |")
    print("|---|---|---|---|")
    for name, (pos, rad, bonds) in cases.items():
        row = [critical_dt(mdl, pos, rad, bonds) for mdl in ("esys", "esys_disc_inertia", "yade")]
        print(f"| {name} | " + " | ".join(f"{v:.3f}" for v in row) + " |")
    print()
    for f in (1.0, 2.0):
        print(f"quasi-viscous matrix, hexagonal cluster r = 0.2, factor {f:g}: "
              f"dt_c = {matrix_critical_dt(factor=f):.3f}")


if __name__ == "__main__":
    main()
