"""Two-disc checks of ESyS-Particle 2.3.5's BrittleBeamPrms bond (CRotBondedInteraction) in 2D.

Verifies the closed-form 2D bond law written down in docs/esys_brittle_beam.md against ESyS
itself, for bonds built in the thesis's call order (bonds created, then
``force2dComputations(True)``) and, for comparison, with 2D mode switched on before the geometry
is read ("2dfirst").

How to run (needs the Debian packages ``esys-particle``; nothing else):

    python3 benchmarks/esys/two_disc_checks.py            # driver: runs every case, prints a table
    python3 benchmarks/esys/two_disc_checks.py --json out.json   # also writes the numbers

The driver runs each case as a separate ESyS job:

    mpirun --allow-run-as-root --oversubscribe -np 2 /usr/bin/esysparticle \
        benchmarks/esys/two_disc_checks.py --case tension 0.5 0.5 thesis

ESyS scripts must run under the ``esysparticle`` launcher (an MPI-enabled Python 3 with
``esys.lsm`` on its path) started by ``mpirun`` with one rank more than the number of worker
processes (here 1 master + 1 worker = ``-np 2``); ``--allow-run-as-root`` is needed when running as
root. With ``-np 1`` ``LsmMpi`` aborts with "wrong number of processes". (Debian's
``/usr/bin/python3`` imports ``esys.lsm`` too, which is enough to inspect the API, but the
simulation scripts were run with ``esysparticle`` under ``mpirun`` only.) The driver itself needs
only the standard library (any python3).

Cases (all with E = 1, nu = 0.3, C = 0.01, tan_phi = 0.6, discs touching, density 1 from the
geometry file):
  tension  r1 r2 order : both discs fixed, disc 2 pulled along the bond by 1e-5 per step until the
                         bond breaks -> kr and the force at break (= Fn_max).
  shear    r1 r2 order : both discs fixed (and not rotating), disc 2 moved sideways by 1e-5 per
                         step -> ks, and the failure criterion at break.
  dynamic  r1 r2 order : both discs free, small random velocities and spins, no damping -> force
                         and torque on both discs each step compared with the closed form
                         (rotations included, so bending and the shear lever arm are tested) and
                         the rotational inertia (torque / angular acceleration).
  bending  r1 r2 order : both discs free, spun in opposite senses until the bond breaks ->
                         relative rotation and failure criterion at break.
"""
import json
import math
import os
import subprocess
import sys

E, NU, C, TAN_PHI = 1.0, 0.3, 0.01, 0.6
G = E / (2.0 * (1.0 + NU))


# ---------------------------------------------------------------- closed form (our notation)
def constants(r1, r2, order, d0=None):
    """Bond constants fixed at creation (docs/esys_brittle_beam.md, section 2)."""
    d0 = r1 + r2 if d0 is None else d0
    if order == "thesis":
        R = 0.5 * d0
        return dict(kr=math.pi * E * R * R / d0, ks=math.pi * G * R * R / d0,
                    kb=math.pi * E * R ** 4 / 4.0 / d0,
                    fn_max=math.pi * C * R * R / TAN_PHI, fs_max=math.pi * C * R * R,
                    mb_max=math.pi * C / TAN_PHI * R ** 4 / 4.0 / R)
    return dict(kr=math.pi * E, ks=math.pi * G, kb=math.pi * E, fn_max=math.pi * C / TAN_PHI,
                fs_max=math.pi * C, mb_max=math.pi * C / TAN_PHI)


def bond_law(k, r1, r2, x1, x2, th1, th2, alpha0):
    """2D force on disc 1 (disc 2 gets minus it), torques on both, and the stored Fn, Fs, Mb."""
    dx, dy = x2[0] - x1[0], x2[1] - x1[1]
    d = math.hypot(dx, dy)
    nx, ny = dx / d, dy / d
    tx, ty = -ny, nx
    r0 = r1 + r2
    dal = math.atan2(dy, dx) - alpha0
    dal = (dal + math.pi) % (2 * math.pi) - math.pi
    fn = k["kr"] * (d - r0)
    fs = k["ks"] * r0 * (dal - 0.5 * (th1 + th2))
    mb = 0.5 * k["kb"] * (th2 - th1)
    f1 = (fn * nx + fs * tx, fn * ny + fs * ty)
    t1 = mb + r1 / r0 * d * fs
    t2 = -mb + r2 / r0 * d * fs
    return f1, t1, t2, fn, fs, mb


def criterion(k, fn, fs, mb):
    return fn / k["fn_max"] + abs(mb) / k["mb_max"] + abs(fs) / k["fs_max"]


# ---------------------------------------------------------------- ESyS side (under esysparticle)
def write_geo(path, r1, r2):
    with open(path, "w") as f:
        f.write("LSMGeometry 1.2\nBoundingBox -5 -5 0.0 5 5 0.0\nPeriodicBoundaries 0 0 0\n"
                "Dimension 2D\nBeginParticles\nSimple\n2\n")
        f.write(f"0 0 0 {r1!r} 0 0\n{r1 + r2!r} 0 0 {r2!r} 1 0\n")
        f.write("EndParticles\nBeginConnect\n1\n0 1 0\nEndConnect\n")


def state(sim):
    out = []
    for p in sorted(sim.getParticleList(), key=lambda p: p.getId()):
        s, qx, qy, qz = p.getOrientation().toTuple()
        m = p.getMass()
        a = p.getLinearAcceleration()
        pos = p.getPosn()
        out.append(dict(x=(pos[0], pos[1]), th=2.0 * math.atan2(qz, s), m=m, r=p.getRad(),
                        f=(m * a[0], m * a[1]), angacc=p.getAngularAcceleration()[2],
                        w=p.getAngularVelocity()[2]))
    return out


def run_case(case, r1, r2, order):
    from esys.lsm import BrittleBeamPrms, LsmMpi
    from esys.lsm.util import Vec3
    geo = f"two_disc_{os.getpid()}.geo"
    write_geo(geo, r1, r2)
    dt = 0.01
    sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
    sim.initVerletModel("RotSphere", 2.2, 0.1)
    sim.setSpatialDomain(Vec3(-5, -5, -1), Vec3(5, 5, 1))
    sim.setTimeStepSize(dt)
    if order == "2dfirst":
        sim.force2dComputations(True)
    sim.readGeometry(geo)
    sim.createInteractionGroup(BrittleBeamPrms("bonded", E, NU, C, TAN_PHI, 0))
    sim.force2dComputations(True)   # thesis order: last, just before running
    sim.setNumTimeSteps(10 ** 7)
    os.remove(geo)
    try:
        res = _measure(sim, Vec3, case, r1, r2, order)
    finally:
        sim.exit()   # always: a worker left behind keeps mpirun waiting
    print("RESULT " + json.dumps(res))


def _measure(sim, Vec3, case, r1, r2, order):
    import random
    k = constants(r1, r2, order)
    r0 = r1 + r2
    res = dict(case=case, r1=r1, r2=r2, order=order, predicted=k)
    step = 1e-5
    if case in ("tension", "shear"):
        sim.setParticleNonDynamic(0)
        sim.setParticleNonDynamic(1)
        hist = []
        for i in range(1, 200000):
            pos = (r0 + i * step, 0.0) if case == "tension" else (r0, i * step)
            sim.moveParticleTo(1, Vec3(pos[0], pos[1], 0.0))
            sim.runTimeStep()
            st = state(sim)
            f1 = st[0]["f"]
            if f1 == (0.0, 0.0):
                break
            d = math.hypot(*pos)
            n = (pos[0] / d, pos[1] / d)
            t = (-n[1], n[0])
            fn = f1[0] * n[0] + f1[1] * n[1]
            fs = f1[0] * t[0] + f1[1] * t[1]
            hist.append((pos, d, fn, fs, st[1]["angacc"], st[1]["m"]))
        pos, d, fn, fs, _, _ = hist[0]
        if case == "tension":
            res["kr_measured"] = fn / (d - r0)
            res["force_at_break"] = hist[-1][2]
            res["force_step_before_break"] = hist[-2][2]
        else:
            res["ks_measured"] = fs / (r0 * math.atan2(pos[1], pos[0]))
            for tag, h in (("last_bonded", hist[-1]), ("before", hist[-2])):
                p, d, fn_m, fs_m, _, _ = h
                res["criterion_" + tag] = criterion(k, fn_m, fs_m, 0.0)
            res["shear_force_at_break"] = hist[-1][3]
            res["normal_force_at_break"] = hist[-1][2]
    else:
        rng = random.Random(12345)
        if case == "dynamic":
            for pid in (0, 1):
                sim.setParticleVelocity(pid, Vec3(rng.uniform(-1, 1) * 1e-4,
                                                  rng.uniform(-1, 1) * 1e-4, 0.0))
                sim.setParticleAngularVelocity(pid, Vec3(0.0, 0.0, rng.uniform(-1, 1) * 1e-3))
            nsteps = 400
        else:   # bending: opposite spins, equal angular momentum magnitude
            st0 = state(sim)
            w0 = 0.2 if order == "thesis" else 0.6
            i1 = 0.4 * st0[0]["m"] * r1 * r1
            i2 = 0.4 * st0[1]["m"] * r2 * r2
            sim.setParticleAngularVelocity(0, Vec3(0.0, 0.0, -w0 * i2 / (i1 + i2)))
            sim.setParticleAngularVelocity(1, Vec3(0.0, 0.0, w0 * i1 / (i1 + i2)))
            nsteps = 20000
        prev = state(sim)
        alpha0 = 0.0
        err_f = err_t = 0.0
        scale_f = scale_t = 0.0
        inertia_ratio = []
        crit = []
        for _it in range(nsteps):
            sim.runTimeStep()
            st = state(sim)
            f1m = st[0]["f"]
            bonded = f1m != (0.0, 0.0)
            f1, t1, t2, fn, fs, mb = bond_law(k, r1, r2, prev[0]["x"], prev[1]["x"],
                                              prev[0]["th"], prev[1]["th"], alpha0)
            if not bonded and max(abs(f1[0]), abs(f1[1]), abs(t1), abs(t2)) > 1e-12:
                break   # the law predicts a force but there is none: the bond is gone
            crit.append((criterion(k, fn, fs, mb), prev[1]["th"] - prev[0]["th"], fn, fs, mb))
            i_sph = [0.4 * p["m"] * p["r"] ** 2 for p in st]
            for j, tq in ((0, t1), (1, t2)):
                if abs(st[j]["angacc"]) > 0 and abs(tq) > 1e-14:
                    inertia_ratio.append(tq / st[j]["angacc"] / (st[j]["m"] * st[j]["r"] ** 2))
            err_f = max(err_f, abs(f1m[0] - f1[0]), abs(f1m[1] - f1[1]),
                        abs(st[1]["f"][0] + f1[0]), abs(st[1]["f"][1] + f1[1]))
            err_t = max(err_t, abs(st[0]["angacc"] * i_sph[0] - t1),
                        abs(st[1]["angacc"] * i_sph[1] - t2))
            scale_f = max(scale_f, abs(f1[0]), abs(f1[1]))
            scale_t = max(scale_t, abs(t1), abs(t2))
            prev = st
        res["steps_compared"] = len(crit)
        res["max_force_error_abs"], res["max_force"] = err_f, scale_f
        res["max_torque_error_abs_with_I_0.4mr2"], res["max_torque"] = err_t, scale_t
        if inertia_ratio:
            res["I_over_m_r2_min"] = min(inertia_ratio)
            res["I_over_m_r2_max"] = max(inertia_ratio)
        res["mass"] = [p["m"] for p in prev]
        if case == "bending":
            res["criterion_last_bonded"] = crit[-1][0]
            res["criterion_before"] = crit[-2][0]
            res["relative_rotation_at_break"] = crit[-1][1]
            res["bending_moment_at_break"] = crit[-1][4]
            res["shear_force_at_break"] = crit[-1][3]
    return res


# ---------------------------------------------------------------- driver (any python3)
CASES = [
    ("tension", 0.5, 0.5, "thesis"), ("tension", 0.2, 1.0, "thesis"),
    ("tension", 0.5, 0.5, "2dfirst"), ("tension", 0.2, 1.0, "2dfirst"),
    ("shear", 0.5, 0.5, "thesis"), ("shear", 0.2, 1.0, "thesis"),
    ("dynamic", 0.5, 0.5, "thesis"), ("dynamic", 0.2, 1.0, "thesis"),
    ("dynamic", 0.5, 0.5, "2dfirst"),
    ("bending", 0.5, 0.5, "thesis"), ("bending", 0.2, 1.0, "thesis"),
    ("bending", 0.5, 0.5, "2dfirst"),
]


def drive(json_path=None):
    here = os.path.abspath(__file__)
    results = []
    for case, r1, r2, order in CASES:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2",
               "/usr/bin/esysparticle", here, "--case", case, str(r1), str(r2), order]
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=3600,
                             cwd=os.environ.get("TMPDIR", "/tmp"))
        line = [l for l in out.stdout.splitlines() if l.startswith("RESULT ")]
        if not line:
            print("FAILED", case, r1, r2, order, out.stdout[-2000:], out.stderr[-2000:])
            continue
        res = json.loads(line[-1][7:])
        results.append(res)
        print(json.dumps(res), flush=True)
    if json_path:
        with open(json_path, "w") as f:
            json.dump(results, f, indent=1)
    return results


if __name__ == "__main__":
    if "--case" in sys.argv:
        i = sys.argv.index("--case")
        run_case(sys.argv[i + 1], float(sys.argv[i + 2]), float(sys.argv[i + 3]), sys.argv[i + 4])
    else:
        jp = sys.argv[sys.argv.index("--json") + 1] if "--json" in sys.argv else None
        drive(jp)
