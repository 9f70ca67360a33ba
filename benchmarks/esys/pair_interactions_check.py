"""ESyS-Particle 2.3.5 checks of the non-bond interactions of the thesis scripts, in the thesis's
call order (groups created, then ``force2dComputations(True)`` just before running).

Measures, for docs/esys_interactions.md:
  elastic   : NRotElastic("e", 1.0, True) force on overlapping pairs (2D k/(r1+r2) or 3D k r0/4?)
              and the tag-mask doubling of elastic1 (0,0,0,0) + elastic2 (0,0,1,1) for pairs with
              tags (0,0), (1,0), (1,1), (1,2), (2,3), (0,2), (0,3);
  dashpot   : LinearDashpot("d", 0.1, 1.0) force (factor (r1+r2), (r1+r2)/2 or pi r_avg^2?), same
              three tag pairs with dashpot1 + dashpot2, and the cutoff (no force once apart);
  friction  : RotFriction("f", 1, 0.6, 0.6, 1, True) normal stiffness of a pair touching when the
              group is made and of a pair that touches only later;
  friction_excl : the same, with a (bond-less) BrittleBeam group and createExclusion before
              force2dComputations, as the thesis scripts do (createExclusion builds the dynamic
              interactions at once, still in 3D mode);
  rotdamp   : DampingPrms("RotDamping", "d", 0.01, 50) on a spinning disc at dt = 0.04: decay of the
              angular velocity per step, and what 50 (max. iterations) does;
  wall      : NRotElasticWall(k = 1) force of a disc pressed into a wall.

Run (Debian packages esys-particle; see two_disc_checks.py for the launcher):
    python3 benchmarks/esys/pair_interactions_check.py          # driver, prints JSON lines
    mpirun --allow-run-as-root --oversubscribe -np 2 /usr/bin/esysparticle \
        benchmarks/esys/pair_interactions_check.py --case elastic
"""
import json
import math
import os
import subprocess
import sys

R = 0.5
OVERLAP = 0.01


def write_geo(path, particles):
    with open(path, "w") as f:
        f.write("LSMGeometry 1.2\nBoundingBox -5 -5 0.0 45 5 0.0\nPeriodicBoundaries 0 0 0\n"
                f"Dimension 2D\nBeginParticles\nSimple\n{len(particles)}\n")
        for i, (x, y, r, tag) in enumerate(particles):
            f.write(f"{x!r} {y!r} 0 {r!r} {i} {tag}\n")
        f.write("EndParticles\nBeginConnect\n0\nEndConnect\n")


def forces(sim):
    out = {}
    for p in sim.getParticleList():
        a = p.getLinearAcceleration()
        out[p.getId()] = (p.getMass() * a[0], p.getMass() * a[1], p.getAngularVelocity()[2],
                          p.getPosn()[0], p.getPosn()[1], p.getMass())
    return out


def run_case(case):
    from esys.lsm import (
        BrittleBeamPrms,
        DampingPrms,
        LinearDashpotPrms,
        LsmMpi,
        NRotElasticPrms,
        NRotElasticWallPrms,
        RotFrictionPrms,
    )
    from esys.lsm.util import Vec3
    dt = 0.04 if case == "rotdamp" else 0.01
    d = 2 * R - OVERLAP
    pairs = [(0.0, (0, 0)), (6.0, (1, 0)), (12.0, (1, 1)), (18.0, (1, 2)), (24.0, (2, 3)),
             (30.0, (0, 2)), (36.0, (0, 3))]   # x offset, tags
    parts = []
    for x0, (ta, tb) in pairs:
        parts += [(x0, 0.0, R, ta), (x0 + d, 0.0, R, tb)]
    if case.startswith("friction"):   # a touching pair; a pair 0.1 apart closing by 0.01/step
        parts = [(0.0, 0.0, R, 0), (d, 0.0, R, 0), (6.0, 0.0, R, 0), (6.0 + 2 * R + 0.1, 0.0, R, 0)]
    if case in ("rotdamp", "wall"):
        parts = [(0.0, R - OVERLAP, R, 0)]
    geo = f"pair_{os.getpid()}.geo"
    write_geo(geo, parts)
    sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
    sim.initVerletModel("RotSphere", 2.2, 0.2)
    sim.setSpatialDomain(Vec3(-5, -5, -1), Vec3(45, 5, 1))
    sim.setTimeStepSize(dt)
    sim.readGeometry(geo)
    os.remove(geo)
    res = {"case": case}
    # elastic_excl, dashpot_excl: as elastic, dashpot, plus a bond-less BrittleBeam group and
    # createExclusion before force2dComputations (the thesis scripts' order)
    try:
        base = case[:-5] if case.endswith("_excl") else case
        if base == "elastic":
            sim.createInteractionGroupTagged(NRotElasticPrms("elastic1", 1.0, True), 0, 0, 0, 0)
            sim.createInteractionGroupTagged(NRotElasticPrms("elastic2", 1.0, True), 0, 0, 1, 1)
        elif base == "dashpot":
            sim.createInteractionGroupTagged(LinearDashpotPrms("dashpot1", 0.1, 1.0), 0, 0, 0, 0)
            sim.createInteractionGroupTagged(LinearDashpotPrms("dashpot2", 0.1, 1.0), 0, 0, 1, 1)
        elif case.startswith("friction"):
            sim.createInteractionGroup(RotFrictionPrms("friction", 1.0, 0.6, 0.6, 1.0, True))
            if case == "friction_excl":
                sim.createInteractionGroup(BrittleBeamPrms("bonded", 1.0, 0.3, 0.01, 0.6, 0))
                sim.createExclusion("bonded", "friction")
        elif case == "rotdamp":
            sim.createInteractionGroup(DampingPrms("RotDamping", "damping2", 0.01, 50))
        elif case == "wall":
            sim.createWall("lowerWall", Vec3(0.0, 0.0, 0.0), Vec3(0.0, 1.0, 0.0))
            sim.createInteractionGroup(NRotElasticWallPrms("lowerWallInteraction", "lowerWall",
                                                           1.0))
        if case in ("elastic_excl", "dashpot_excl"):   # as friction_excl
            sim.createInteractionGroup(BrittleBeamPrms("bonded", 1.0, 0.3, 0.01, 0.6, 0))
            sim.createExclusion("bonded", base + "1")
        sim.force2dComputations(True)
        sim.setNumTimeSteps(10 ** 6)
        case = base if case in ("elastic_excl", "dashpot_excl") else case
        if case in ("elastic", "dashpot", "wall"):
            for pid in range(len(parts)):
                sim.setParticleNonDynamic(pid)
            if case == "dashpot":
                for k in range(len(pairs)):
                    sim.setParticleVelocity(2 * k + 1, Vec3(0.001, 0.002, 0.0))
            sim.runTimeStep()
            f = forces(sim)
            if case == "wall":
                res["force_y"] = f[0][1]
                res["2d_k"] = 1.0 * OVERLAP
                res["3d_pi_r_k"] = math.pi * R * OVERLAP
            else:
                for k, (_x0, (ta, tb)) in enumerate(pairs):
                    res[f"tags_{ta}{tb}"] = f[2 * k][:2]
                res["pred_2d_single"] = (-(1.0 / (2 * R)) * OVERLAP if case == "elastic"
                                         else (0.1 * 2 * R * 0.001 / d, 0.1 * 2 * R * 0.002 / d))
                res["pred_3d_single"] = (-(1.0 * (2 * R) / 4) * OVERLAP if case == "elastic"
                                         else (0.1 * math.pi * R * R * 0.001 / d,
                                               0.1 * math.pi * R * R * 0.002 / d))
        elif case.startswith("friction"):
            for pid in range(4):
                sim.setParticleNonDynamic(pid)
            sim.runTimeStep()
            f = forces(sim)
            res["touching_from_start_fx"] = f[0][0]
            for i in range(1, 20):   # close the second gap: 0.01 per step
                sim.moveParticleTo(3, Vec3(6.0 + 2 * R + 0.1 - 0.01 * i, 0.0, 0.0))
                sim.runTimeStep()
                f = forces(sim)
                if f[2][0] != 0.0:
                    res["later_contact_overlap"] = 2 * R - (f[3][3] - f[2][3])
                    res["later_contact_fx"] = f[2][0]
                    break
            res["pred_2d_k_unscaled_fx"] = -1.0 * OVERLAP
            res["pred_3d_k_r0_over_4_fx"] = -(2 * R / 4) * OVERLAP
        elif case == "rotdamp":
            for w0 in (1.0, 0.0005):
                sim.setParticleAngularVelocity(0, Vec3(0.0, 0.0, w0))
                ws = []
                for _ in range(5):
                    sim.runTimeStep()
                    ws.append(forces(sim)[0][2])
                res[f"w0={w0:g}"] = ws
                res[f"ratio_w0={w0:g}"] = [ws[i + 1] / ws[i] for i in range(4)]
            res["pred_1_minus_g_dt"] = 1 - 0.01 * dt
            res["pred_1_over_1_plus_g_dt"] = 1 / (1 + 0.01 * dt)
            res["pred_1_minus_g_dt_plus_sq"] = 1 - 0.01 * dt + (0.01 * dt) ** 2
    finally:
        sim.exit()
    print("RESULT " + json.dumps(res))


def drive():
    here = os.path.abspath(__file__)
    for case in ("elastic", "elastic_excl", "dashpot", "dashpot_excl", "friction",
                 "friction_excl", "rotdamp", "wall"):
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2",
               "/usr/bin/esysparticle", here, "--case", case]
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=1200,
                             cwd=os.environ.get("TMPDIR", "/tmp"))
        line = [ln for ln in out.stdout.splitlines() if ln.startswith("RESULT ")]
        print(line[-1][7:] if line else
              f"FAILED {case} {out.stdout[-1500:]} {out.stderr[-1500:]}", flush=True)


if __name__ == "__main__":
    if "--case" in sys.argv:
        run_case(sys.argv[sys.argv.index("--case") + 1])
    else:
        drive()
