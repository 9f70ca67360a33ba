"""ESyS-Particle 2.3.5 side of benchmarks/esys/vs_ours.py: a bonded sample read from an
LSMGeometry file (benchmarks/esys/geo.py: our packing, our bond pair list as connections),
loaded in uniaxial tension or biaxial compression as our scenes ``bonded_calibration_tension``
and ``bonded_calibration_biaxial`` are (scenes/calibration.py), writing a time series whose
columns are the ones our recorder writes, so that analysis/bonded.py reads both.

Run under ESyS (1 master + 1 worker; standard library only)::

    mpirun --allow-run-as-root --oversubscribe -np 2 /usr/bin/esysparticle \
        benchmarks/esys/esys_bonded.py --args ARGS.json

ARGS.json: geo, out (csv), kind (tension | biaxial), width, height, dt, steps, strain_rate, t0,
t1, confining_stress, young, poisson, cohesion, tan_phi, newton_damping (Cundall local damping
of translations and rotations, as YADE's NewtonIntegrator damping), rot_damping (viscous spin
damping, RotDampingPrms), wall_k (NRotElasticWall normal stiffness), row_k (NRotBondedWall
stiffness of the tension rows), wall_mass (side walls), record_every, order ("thesis": bonds
made, then force2dComputations(True), as the thesis scripts; "2dfirst": 2D mode before the
geometry is read), friction_k (RotFriction normal and shear stiffness after a break, thesis 1.0),
friction_mu, grid_spacing, verlet_dist.

What is ESyS's and what is the same as ours:
- bonds: ``BrittleBeamPrms("bonded", E, nu, C, tan_phi, 0)`` on the file's connections (tag 0),
  broken pairs -> ``RotFrictionPrms("friction", k, mu, mu, k, True)`` via
  ``createExclusion("bonded", "friction")`` (thesis scripts);
- damping: ``LocalDampingPrms`` + ``RotLocalDampingPrms`` (Cundall local damping, newton_damping)
  and ``RotDampingPrms`` (rot_damping), created after the interactions;
- tension: particles tagged 1 / 2 (centres within r_max of the bottom / top edge) bonded to the
  bottom (fixed) / top wall (``NRotBondedWallPrms``, k = row_k; ours ties the rows rigidly);
  the top wall moves up at strain_rate x H0 after the linear t0..t1 ramp (``moveWallBy`` before
  each step); row reactions = the walls' forces;
- biaxial: four planar walls with ``NRotElasticWallPrms`` (k = wall_k; ours: a YADE Box with
  kn = E r per disc); bottom fixed, top moving down at strain_rate x H0 after the ramp; left and
  right walls are force-controlled bodies of mass wall_mass integrated here (as YADE does ours:
  contact force + confining_stress x current height, ramped over the first t0 steps, Cundall
  damping newton_damping, symplectic Euler), moved with ``moveWallBy``.
Columns: step, time, <wall>_pos (inner face), <wall>_force (force of the particles on the wall
along its axis), and for tension top_row_fy, bottom_row_fy; n_broken is not counted (-1).
"""

import json
import math
import sys
import time


def ramp(step, t0, t1):
    if step <= t0:
        return 0.0
    if step >= t1 or t1 <= t0:
        return 1.0
    return (step - t0) / (t1 - t0)


def main(a):
    from esys.lsm import (
        BrittleBeamPrms,
        LocalDampingPrms,
        LsmMpi,
        NRotBondedWallPrms,
        NRotElasticWallPrms,
        RotDampingPrms,
        RotFrictionPrms,
        RotLocalDampingPrms,
    )
    from esys.lsm.util import Vec3

    w, h, dt = a["width"], a["height"], a["dt"]
    sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
    sim.initVerletModel("RotSphere", a.get("grid_spacing", 2.2), a.get("verlet_dist", 0.1))
    sim.setSpatialDomain(Vec3(-3 * w, -h, -1.0), Vec3(4 * w, 3 * h, 1.0))
    sim.setTimeStepSize(dt)
    if a.get("order", "thesis") == "2dfirst":
        sim.force2dComputations(True)
    sim.readGeometry(a["geo"])
    kind = a["kind"]
    walls = {"bottom": ((0.0, 0.0), (0.0, 1.0), 1), "top": ((0.0, h), (0.0, -1.0), 1)}
    if kind == "biaxial":
        walls["left"] = ((0.0, 0.0), (1.0, 0.0), 0)
        walls["right"] = ((w, 0.0), (-1.0, 0.0), 0)
    for name, (p, n, _ax) in walls.items():
        sim.createWall(name, Vec3(p[0], p[1], 0.0), Vec3(n[0], n[1], 0.0))
    sim.createInteractionGroup(BrittleBeamPrms("bonded", a["young"], a["poisson"],
                                               a["cohesion"], a["tan_phi"], 0))
    k_f = a.get("friction_k", 1.0)
    mu = a.get("friction_mu", 0.6)
    sim.createInteractionGroup(RotFrictionPrms("friction", k_f, mu, mu, k_f, True))
    sim.createExclusion("bonded", "friction")
    if kind == "tension":
        sim.createInteractionGroup(NRotBondedWallPrms("wb_bottom", "bottom", a["row_k"], 1))
        sim.createInteractionGroup(NRotBondedWallPrms("wb_top", "top", a["row_k"], 2))
        igroup = {"bottom": "wb_bottom", "top": "wb_top"}
    else:
        igroup = {}
        for name in walls:
            sim.createInteractionGroup(NRotElasticWallPrms("we_" + name, name, a["wall_k"]))
            igroup[name] = "we_" + name
    if a["newton_damping"] > 0:
        sim.createInteractionGroup(LocalDampingPrms("local_damping", a["newton_damping"]))
        sim.createInteractionGroup(RotLocalDampingPrms("rot_local_damping",
                                                       a["newton_damping"]))
    if a["rot_damping"] > 0:
        sim.createInteractionGroup(RotDampingPrms("rot_damping", a["rot_damping"], 50))
    # number of intact bonds, summed over the group, every record_every steps (one line per save)
    from esys.lsm import InteractionScalarFieldSaverPrms
    count_file = a["out"] + ".bonds"
    sim.createFieldSaver(InteractionScalarFieldSaverPrms(
        "bonded", "count", count_file, "SUM", 0, int(a["steps"]) + 1, int(a["record_every"])))
    if a.get("order", "thesis") == "thesis":
        sim.force2dComputations(True)
    sim.setNumTimeSteps(int(a["steps"]) + 10)

    v_top = a["strain_rate"] * h * (1.0 if kind == "tension" else -1.0)
    pos = {name: (p[ax], ax) for name, (p, _n, ax) in walls.items()}
    side_v = {"left": 0.0, "right": 0.0}
    side_sign = {"left": 1.0, "right": -1.0}
    m_wall = a.get("wall_mass", 10.0)
    damp = a["newton_damping"]
    cols = ["step", "time"] + [f"{n}_{q}" for n in walls for q in ("pos", "force")]
    if kind == "tension":
        cols += ["top_row_fx", "top_row_fy", "bottom_row_fx", "bottom_row_fy"]
    cols += ["n_broken"]
    out = open(a["out"], "w")
    out.write(",".join(cols) + "\n")
    every = int(a["record_every"])
    t_start = time.time()
    t_loop = t_step = 0.0

    def wall_force(name):
        # getWallForce is the force of the wall on the particles (measured: negative on a top
        # wall pushed up by a compressed sample); ours records the particles' force on the wall
        f = sim.getWallForce(name)
        return -f[0], -f[1]

    if a.get("check_geo"):
        check = []
        for p in sim.getParticleList():
            q = p.getPosn()
            check.append([p.getId(), q[0], q[1], q[2], p.getRad(), p.getTag(), p.getMass()])
        json.dump(check, open(a["out"] + ".particles.json", "w"))
    try:
        for step in range(int(a["steps"]) + 1):
            if step % every == 0 or step == int(a["steps"]):
                row = {"step": step, "time": step * dt, "n_broken": -1}
                for name in walls:
                    fx, fy = wall_force(name) if step > 0 else (0.0, 0.0)
                    row[name + "_pos"] = pos[name][0]
                    row[name + "_force"] = (fx, fy)[pos[name][1]]
                    if kind == "tension":
                        row[name + "_row_fx"], row[name + "_row_fy"] = fx, fy
                out.write(",".join(str(row[c]) if c == "n_broken" else repr(row[c])
                                   for c in cols) + "\n")
            if step == int(a["steps"]):
                break
            t0 = time.time()
            dy = v_top * ramp(step, a["t0"], a["t1"]) * dt
            if dy:
                sim.moveWallBy("top", Vec3(0.0, dy, 0.0))
                pos["top"] = (pos["top"][0] + dy, 1)
            if kind == "biaxial":
                length = pos["top"][0] - pos["bottom"][0]
                f_req = a["confining_stress"] * length * ramp(step, 0, a["t0"])
                for name in ("left", "right"):
                    fc = wall_force(name)[0] if step > 0 else 0.0
                    f = fc + side_sign[name] * f_req
                    v = side_v[name]
                    if damp and f * v != 0.0:   # YADE's Cundall damping of the wall
                        f *= 1.0 - damp * math.copysign(1.0, f * v)
                    v += f / m_wall * dt
                    side_v[name] = v
                    if v:
                        sim.moveWallBy(name, Vec3(v * dt, 0.0, 0.0))
                        pos[name] = (pos[name][0] + v * dt, 0)
            t1 = time.time()
            sim.runTimeStep()
            t_step += time.time() - t1
            t_loop += time.time() - t0
    finally:
        out.close()
        sim.exit()
    meta = {"wall_s": time.time() - t_start, "loop_s": t_loop, "step_s": t_step,
            "steps": int(a["steps"]), "dt": dt}
    print("RESULT " + json.dumps(meta), flush=True)


if __name__ == "__main__":
    args = json.loads(open(sys.argv[sys.argv.index("--args") + 1]).read())
    main(args)
