"""ESyS-Particle 2.3.5 side of the quasi-viscous matrix scenes on our packings: the thesis's
chapter-7 "ductile matrix" appendix script (a bonded layer in the matrix) and the matrix alone
(our ``viscous_pure_shear`` calibration scene), timed (benchmarks/dem/matrix_speed.py, issue 15
item 4) or recorded for a side-by-side comparison (benchmarks/esys/ductile_vs_ours.py, issue 12
item 3(b), (c)).

Run under ESyS (1 master + W workers; standard library only)::

    mpirun --allow-run-as-root --oversubscribe --mca mpi_yield_when_idle 1 -np W+1 \
        /usr/bin/esysparticle benchmarks/esys/esys_ductile.py --args ARGS.json

ARGS.json: geo (benchmarks/esys/geo.py: our packing, tag 1 = layer discs, connections = the
layer's bond pairs; none for the matrix alone), workers, width, height, dt, warmup, steps,
strain_rate, confining_stress, cohesion (None: no bonds, no friction), rmax; optional: t0, t1
(side-wall speed ramped linearly over t0..t1 and the confining force over 0..t0, as our
controllers; default 0: full speed and force from the first step), stiffness (NRotElastic k,
1), viscosity (LinearDashpot alpha, 0.1), cutoff (1), double ("thesis": the second elastic /
dashpot groups with tag mask (0, 0, 1, 1), i.e. every pair whose larger tag is odd, layer-matrix
included, as the thesis's script; "layer_layer": mask (1, 1, 1, 1), both discs layer, as ours;
"none"), rot_damping (RotDampingPrms, 0.01), wall_k (NRotElasticWall k, 1), density (None: the
file's pi r^2; else ``setParticleDensity`` after 2D mode: m = rho pi r^2, I = 0.5 m r^2, ours),
out (a directory: record the run; none: timing only), record_every, snapshot_every, wall_mass
(None: ESyS's ``applyForceToWall``; a mass: the top and bottom walls integrated here as ours,
symplectic Euler on contact force + confining force, no damping, moved by ``moveWallBy``).

Interactions as the thesis's ductile setup: ``NRotElasticPrms`` (k, scaling on) and
``LinearDashpotPrms`` (alpha, cutoff) on every pair (tag mask 0), a second pair of each as
``double`` says, ``BrittleBeamPrms`` bonds (E 1, nu 0.3, C, tan phi 0.6) on the connections,
``RotFrictionPrms`` between layer discs after a break, ``RotDampingPrms``; four
``NRotElasticWallPrms`` walls (the thesis's side walls are soft-bonded, ours free: the same
simplification as scenes/ch7.py); side walls moved apart by ``moveWallBy`` each step
(strain_rate x width / 2 each), top and bottom pushed with confining_stress x the current
width (``applyForceToWall``: ESyS moves a wall until its springs balance the force, a massless
quasi-static wall; ours are walls with mass), as the thesis's runner does.
``force2dComputations(True)`` after the groups (the thesis's order).

Recorded (``out``): ``timeseries.csv`` every record_every steps (step, time, <wall>_pos = the
wall's plane (inner face), <wall>_force = the particles' force on it along its axis, as our
recorder), ``bonds.<k>.dat`` (ESyS field saver RAW_WITH_POS_ID of the bond group every
record_every steps: the intact bonds with both discs' positions), ``snap_<step>.json`` every
snapshot_every steps and at the end (id, x, y, radius, tag, mass of every disc),
``meta.json``. benchmarks/esys/esys_run.py turns them into our run-directory contract. Prints
one ``RESULT {json}`` line: the wall time of the timed steps (loop_s), steps, particles.
"""

import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # ESyS runs this as a script
from esys_bonded import ramp  # noqa: E402  (the same ramp as our controllers)

DOUBLE_MASKS = {"thesis": (0, 0, 1, 1), "layer_layer": (1, 1, 1, 1)}


def snapshot(sim, path, step):
    rows = []
    for p in sim.getParticleList():
        q = p.getPosn()
        rows.append([p.getId(), q[0], q[1], p.getRad(), p.getTag(), p.getMass()])
    with open(path, "w") as f:
        json.dump({"step": step, "particles": rows}, f)


def main(a):
    from esys.lsm import (
        BrittleBeamPrms,
        InteractionScalarFieldSaverPrms,
        LinearDashpotPrms,
        LsmMpi,
        NRotElasticPrms,
        NRotElasticWallPrms,
        RotDampingPrms,
        RotFrictionPrms,
    )
    from esys.lsm.util import Vec3

    w, h, dt = a["width"], a["height"], a["dt"]
    nw = int(a["workers"])
    k, alpha = a.get("stiffness", 1.0), a.get("viscosity", 0.1)
    cutoff = a.get("cutoff", 1.0)
    bonded = a.get("cohesion") is not None
    sim = LsmMpi(numWorkerProcesses=nw, mpiDimList=[nw, 1, 1])
    sim.initVerletModel("RotSphere", 2.2 * a["rmax"], 0.1)
    sim.setSpatialDomain(Vec3(-0.5 * w, -0.5 * h, -1.0), Vec3(1.5 * w, 1.5 * h, 1.0))
    sim.setTimeStepSize(dt)
    sim.readGeometry(a["geo"])
    sim.createInteractionGroupTagged(NRotElasticPrms("elastic1", k, True), 0, 0, 0, 0)
    sim.createInteractionGroupTagged(LinearDashpotPrms("dashpot1", alpha, cutoff), 0, 0, 0, 0)
    double = a.get("double", "thesis")
    if double in DOUBLE_MASKS:
        m = DOUBLE_MASKS[double]
        sim.createInteractionGroupTagged(NRotElasticPrms("elastic2", k, True), *m)
        sim.createInteractionGroupTagged(LinearDashpotPrms("dashpot2", alpha, cutoff), *m)
    elif double != "none":
        raise ValueError(f"double = {double!r}: allowed {sorted(DOUBLE_MASKS)} or 'none'")
    if bonded:
        sim.createInteractionGroup(BrittleBeamPrms("bonded", 1.0, 0.3, a["cohesion"], 0.6, 0))
        sim.createInteractionGroupTagged(RotFrictionPrms("friction1", 1.0, 0.6, 0.6, 1.0, True),
                                         1, 1, 1, 1)
        sim.createExclusion("bonded", "friction1")
    if a.get("rot_damping", 0.01) > 0:
        sim.createInteractionGroup(RotDampingPrms("rot_damping", a.get("rot_damping", 0.01), 50))
    walls = {"left": ((0.0, 0.0), (1.0, 0.0), 0), "right": ((w, 0.0), (-1.0, 0.0), 0),
             "bottom": ((0.0, 0.0), (0.0, 1.0), 1), "top": ((0.0, h), (0.0, -1.0), 1)}
    for name, (p, n, _ax) in walls.items():
        sim.createWall(name, Vec3(p[0], p[1], 0.0), Vec3(n[0], n[1], 0.0))
        sim.createInteractionGroup(NRotElasticWallPrms("w_" + name, name, a.get("wall_k", 1.0)))
    total = int(a["warmup"]) + int(a["steps"])
    out = a.get("out")
    every = int(a.get("record_every", 100))
    if out:
        os.makedirs(out, exist_ok=True)
        if bonded:
            sim.createFieldSaver(InteractionScalarFieldSaverPrms(
                "bonded", "count", os.path.join(out, "bond_count.dat"), "SUM", 0, total, every))
            sim.createFieldSaver(InteractionScalarFieldSaverPrms(
                "bonded", "count", os.path.join(out, "bonds.dat"), "RAW_WITH_POS_ID", 0, total,
                every))
    sim.force2dComputations(True)
    if a.get("density") is not None:  # on the workers, after 2D mode: disc mass and inertia
        sim.setParticleDensity(0, 0, float(a["density"]))
    sim.setNumTimeSteps(total + 10)
    t0, t1 = int(a.get("t0", 0)), int(a.get("t1", 0))
    v = 0.5 * a["strain_rate"] * w
    width = w
    pos = {"left": 0.0, "right": w}
    n_particles = len(sim.getParticleList())
    t_loop = 0.0
    snap_every = int(a.get("snapshot_every", 0))
    ts = None
    if out:
        snapshot(sim, os.path.join(out, "snap_0.json"), 0)
        ts = open(os.path.join(out, "timeseries.csv"), "w")
        ts.write("step,time," + ",".join(f"{n}_pos,{n}_force" for n in walls) + "\n")

    def record(step):
        row = [str(step), repr(step * dt)]
        for name, (_p, _n, ax) in walls.items():
            f = sim.getWallForce(name)  # the wall's force on the particles: negated
            q = pos[name] if ax == 0 else sim.getWallPosition(name)[1]
            row += [repr(float(q)), repr(-float(f[ax]) if step > 0 else 0.0)]
        ts.write(",".join(row) + "\n")

    # walls moved every `wall_every` steps by that many steps' displacement (1: the thesis's
    # runner; each call is a master-worker round trip, ~ms on a loaded machine)
    wall_every = max(1, int(a.get("wall_every", 1)))
    m_wall = a.get("wall_mass")  # None: ESyS's applyForceToWall
    wall_v = {"bottom": 0.0, "top": 0.0}
    t_start = time.time()
    try:
        for step in range(total):
            if ts is not None and step % every == 0:
                record(step)
            if out and snap_every and step and step % snap_every == 0:
                snapshot(sim, os.path.join(out, f"snap_{step}.json"), step)
            t_a = time.time()
            if step % wall_every == 0:
                dx = v * dt * wall_every * (ramp(step, t0, t1) if t1 > 0 else 1.0)
                if dx:
                    sim.moveWallBy("left", Vec3(-dx, 0.0, 0.0))
                    sim.moveWallBy("right", Vec3(dx, 0.0, 0.0))
                    pos["left"] -= dx
                    pos["right"] += dx
                    width += 2.0 * dx
                f = a["confining_stress"] * width * (ramp(step, 0, t0) if t0 > 0 else 1.0)
                if m_wall is not None:  # walls of mass m_wall, as ours (no damping)
                    for name, sign in (("bottom", 1.0), ("top", -1.0)):
                        fc = -sim.getWallForce(name)[1] if step > 0 else 0.0
                        wall_v[name] += (fc + sign * f) / m_wall * dt * wall_every
                        if wall_v[name]:
                            sim.moveWallBy(name, Vec3(0.0, wall_v[name] * dt * wall_every, 0.0))
                elif f > 0:  # ESyS's iteration does not converge for a zero force
                    sim.applyForceToWall("w_bottom", Vec3(0.0, f, 0.0))
                    sim.applyForceToWall("w_top", Vec3(0.0, -f, 0.0))
            sim.runTimeStep()
            if step >= int(a["warmup"]):
                t_loop += time.time() - t_a
        if ts is not None:
            record(total)
            snapshot(sim, os.path.join(out, f"snap_{total}.json"), total)
    finally:
        if ts is not None:
            ts.close()
        sim.exit()
    res = {"loop_s": t_loop, "wall_s": time.time() - t_start, "steps": int(a["steps"]),
           "particles": n_particles, "workers": nw, "dt": dt}
    if out:
        with open(os.path.join(out, "meta.json"), "w") as f:
            json.dump(res, f, indent=1)
    print("RESULT " + json.dumps(res), flush=True)


if __name__ == "__main__":
    main(json.loads(open(sys.argv[sys.argv.index("--args") + 1]).read()))
