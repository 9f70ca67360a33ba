"""Boundary controllers: one implementation used by every scene (model units).

A controller is called once per step, between ``O.step()`` calls, with the step about to run.
Walls are YADE ``Box`` bodies; a wall's *axis* (0 = x, 1 = y) is its normal direction.

- :class:`DisplacementWall` moves a kinematic wall at velocity ``v(step)``: zero before ``t0``,
  ramped linearly to ``velocity`` between steps ``t0`` and ``t1`` (the thesis's ramp), constant
  after.
- :class:`ForceWall` is a dynamic wall that moves only along its normal under the particle
  forces plus an applied force ``F = force + force_per_length * current_length`` (the thesis's
  ``f * length``), ramped in over ``[0, ramp_steps]``; it carries the contact forces of the
  particle rows bonded to it.
- :class:`BoundRow` ties boundary particles to a wall; :class:`RotatingWall` turns a side wall
  about its mid-point with the shear.
- Compositions: :func:`pure_shear`, :func:`simple_shear`, :func:`sub_simple_shear`.

Note: a DisplacementWall's ``axis`` is the direction it moves in (the top wall of a shear
scene moves along x, its normal is y).
"""

from __future__ import annotations

from dataclasses import dataclass


def ramp(step: int, t0: int, t1: int) -> float:
    """Linear ramp factor: 0 before t0, (step - t0) / (t1 - t0) between, 1 after."""
    if step <= t0:
        return 0.0
    if step >= t1 or t1 <= t0:
        return 1.0
    return (step - t0) / (t1 - t0)


@dataclass
class DisplacementWall:
    """Wall moving along ``axis`` at ``velocity`` (length / time) after a ramp (sets only that
    velocity component)."""

    name: str
    body_id: int
    axis: int
    velocity: float
    t0: int = 0
    t1: int = 0

    def target_velocity(self, step: int) -> float:
        return self.velocity * ramp(step, self.t0, self.t1)

    def apply(self, O, step: int) -> None:
        # only this axis' component: a wall can be driven along x while a ForceWall moves it
        # along y (sub-simple shear); the other components of a kinematic wall stay zero
        st = O.bodies[self.body_id].state
        v = st.vel
        v[self.axis] = self.target_velocity(step)
        st.vel = v

    def target_position(self, x0: float, step: int, dt: float) -> float:
        """Exact position the ramp implies after ``step`` steps (for tests)."""
        return x0 + dt * sum(self.target_velocity(k) for k in range(step))


@dataclass
class ForceWall:
    """Wall pushed along ``-normal_sign`` with a requested force, free along its normal only.

    ``length_ids``: two wall ids whose distance along ``length_axis`` is the model's current
    length (for ``force_per_length``); ``normal_sign`` is +1 if the wall faces +axis.
    """

    name: str
    body_id: int
    axis: int
    normal_sign: float
    force: float = 0.0
    force_per_length: float = 0.0
    ramp_steps: int = 0
    length_ids: tuple[int, int] | None = None
    length_axis: int = 0
    length_offset: float = 0.0  # subtracted from the centre distance (e.g. 2 wall half widths)
    row_ids: tuple = ()  # particles bonded to this wall (BoundRow "bonded"): see apply
    last_row_force: float = 0.0

    def requested_force(self, O, step: int) -> float:
        f = self.force
        if self.force_per_length and self.length_ids is not None:
            a, b = self.length_ids
            length = abs(O.bodies[a].state.pos[self.length_axis]
                         - O.bodies[b].state.pos[self.length_axis]) - self.length_offset
            f += self.force_per_length * length
        return f * ramp(step, 0, self.ramp_steps)

    def apply(self, O, step: int) -> None:
        f = [0.0, 0.0, 0.0]
        # the wall faces +axis (normal_sign = +1) when particles lie on its + side: push it there
        f[self.axis] = self.normal_sign * self.requested_force(O, step)
        if self.row_ids:
            # a bonded row cannot move by its own contact forces (its translations are blocked
            # and driven with the wall): the wall carries them, wall and row move as one body.
            # They are the forces of the last step (explicit, one step behind).
            fo = O.forces.f
            self.last_row_force = sum(fo(int(i))[self.axis] for i in self.row_ids)
            f[self.axis] += self.last_row_force
        O.forces.setPermF(self.body_id, f)


def make_wall(O, center, half_extents, material, dynamic: bool, axis: int, mass: float = 1.0):
    """A Box wall; a dynamic one is free only along ``axis`` and needs mass and inertia
    (zero inertia gave NaN, ../shared/docs/esys-to-yade.md)."""
    from yade import utils

    from yade_scripts.engines import WALL_MASK

    b = utils.box(center=center, extents=half_extents, fixed=not dynamic, material=material)
    b.groupMask = WALL_MASK
    if dynamic:
        b.state.mass = mass
        b.state.inertia = (mass, mass, mass)
        b.state.blockedDOFs = "".join(c for i, c in enumerate("xyz") if i != axis) + "XYZ"
    return O.bodies.append(b)


@dataclass
class BoundRow:
    """Boundary particles tied to a wall (ESyS ``NRotBondedWall`` / ``NRotSoftBondedWall``).

    ``mode="bonded"``: the particles move with the wall (velocity = wall velocity + wall angular
    velocity x lever arm; all translations blocked, so contacts cannot move them).
    ``mode="soft"``: the particles move with the wall only along the wall's normal ``axis`` and
    slide freely along it (that translation blocked and driven; the other one free).
    Works with kinematic walls (a DisplacementWall or RotatingWall drives the wall). Call
    :meth:`setup` once after the particles exist (it sets blockedDOFs); the controller must come
    after the wall's own controller in the list.
    """

    name: str
    wall_id: int
    particle_ids: list
    axis: int
    mode: str = "bonded"

    def setup(self, O) -> None:
        if self.mode not in ("bonded", "soft"):
            raise ValueError(f"BoundRow {self.name}: mode must be 'bonded' or 'soft'")
        blocked = "xyzXYZ" if self.mode == "bonded" else "xyz"[self.axis] + "zXY"
        for i in self.particle_ids:
            O.bodies[int(i)].state.blockedDOFs = blocked

    def apply(self, O, step: int) -> None:
        w = O.bodies[self.wall_id].state
        v, om, c = w.vel, w.angVel, w.pos
        for i in self.particle_ids:
            s = O.bodies[int(i)].state
            if self.mode == "bonded":
                rx, ry = s.pos[0] - c[0], s.pos[1] - c[1]
                s.vel = (v[0] - om[2] * ry, v[1] + om[2] * rx, 0.0)
            else:
                vel = s.vel
                vel[self.axis] = v[self.axis]
                s.vel = vel

    def reaction(self, O):
        """Sum of the contact forces on the row (what the wall must exert to hold it)."""
        fx = fy = 0.0
        for i in self.particle_ids:
            f = O.forces.f(int(i))
            fx += f[0]
            fy += f[1]
        return fx, fy


@dataclass
class RotatingWall:
    """Side wall turning about its mid-point so that it stays parallel to the sheared sample
    (simple shear): the angle from vertical is atan(shift / height) with ``shift`` the current
    relative x displacement of the top and bottom walls (``2 s`` when each moves by ``s``: the
    thesis's atan(2 shift / height)). Kinematic: its angular velocity is set so that the angle
    after the step equals the target implied by the shear walls' positions after the step.
    Must come after the shear walls' controllers (it reads their velocities)."""

    name: str
    body_id: int
    top_id: int
    bottom_id: int
    height: float
    x_rel0: float  # top x minus bottom x at zero shear (saved in the scene info)

    def target_angle(self, O, dt_ahead: float = 0.0) -> float:
        """Tilt from vertical (clockwise positive) implied by the shear walls' positions
        ``dt_ahead`` later."""
        import math

        t, b = O.bodies[self.top_id].state, O.bodies[self.bottom_id].state
        rel = (t.pos[0] + t.vel[0] * dt_ahead) - (b.pos[0] + b.vel[0] * dt_ahead)
        return math.atan((rel - self.x_rel0) / self.height)

    def current_angle(self, O) -> float:
        """Current tilt, clockwise positive (rotation about z only: ori = (0, 0, s, c))."""
        import math

        q = O.bodies[self.body_id].state.ori
        return -2.0 * math.atan2(q[2], q[3])

    def apply(self, O, step: int) -> None:
        target = self.target_angle(O, O.dt)
        om = -(target - self.current_angle(O)) / O.dt  # clockwise = negative about +z
        O.bodies[self.body_id].state.angVel = (0.0, 0.0, om)


def wall_reaction(O, body_id: int, axis: int) -> float:
    """Force the particles exert on a wall along ``axis`` (YADE's force on the body)."""
    return float(O.forces.f(body_id)[axis])


def pure_shear(info: dict, loading: dict) -> list:
    """Pure shear composed from the walls above: left/right walls move apart at
    ``strain_rate * width0 / 2`` each (after the t0..t1 ramp), top/bottom walls are pushed with
    ``confining_stress x`` the current left-right distance (ramped in over t0). ``info["walls"]``
    holds [body id, axis, face offset, ...] for left, right, bottom, top."""
    wl = info["walls"]
    v = 0.5 * loading["strain_rate"] * info["width0"]
    t = info["wall_half"]
    lids = (wl["left"][0], wl["right"][0])
    t0, t1 = loading["t0"], loading["t1"]
    ctrls = [DisplacementWall("left", wl["left"][0], 0, -v, t0, t1),
             DisplacementWall("right_extension", wl["right"][0], 0, v, t0, t1)]
    for name, sign in (("bottom", 1.0), ("top", -1.0)):
        ctrls.append(ForceWall(name, wl[name][0], 1, sign, 0.0, loading["confining_stress"],
                               t0, lids, 0, 2 * t))
    return ctrls


def simple_shear(info: dict, loading: dict) -> list:
    """Dextral simple shear (thesis ch. 8) composed from the walls above: the top wall moves
    +x and the bottom wall -x, each at ``shear_rate * height0 / 2`` after the t0..t1 ramp, so
    the shear strain gamma = 2 shift / height0 grows at ``shear_rate``; the particle rows
    bonded to them (``info["rows"]`` top_row / bottom_row, optional) move with them; the side
    walls turn about their mid-points to atan(2 shift / height0). ``info``: ``walls`` (left,
    right, bottom, top: [body id, axis, face offset, ...]), ``height0`` (distance of the top
    and bottom inner faces), optional ``x_rel0`` (top minus bottom x at zero shear, default 0).
    """
    wl = info["walls"]
    v = 0.5 * loading["shear_rate"] * info["height0"]
    t0, t1 = loading["t0"], loading["t1"]
    top, bottom = wl["top"][0], wl["bottom"][0]
    ctrls = [DisplacementWall("top_shear", top, 0, v, t0, t1),
             DisplacementWall("bottom_shear", bottom, 0, -v, t0, t1)]
    rows = info.get("rows", {})
    for name, wall in (("top_row", top), ("bottom_row", bottom)):
        if rows.get(name):
            ctrls.append(BoundRow(name, wall, rows[name], 1, "bonded"))
    for side in ("left", "right"):
        ctrls.append(RotatingWall(side, wl[side][0], top, bottom, info["height0"],
                                  info.get("x_rel0", 0.0)))
    return ctrls


def sub_simple_shear(info: dict, loading: dict) -> list:
    """Sub-simple shear (thesis ch. 8): simple shear at ``shear_rate`` plus horizontal
    extension at ``strain_rate`` (side walls moving apart at ``strain_rate * width0 / 2``
    each, while they turn), and a constant force ``confining_force`` pushing the top and bottom
    walls inward (ramped in over t0). The top/bottom walls must be dynamic along y
    (``make_wall(..., dynamic=True, axis=1)``); their bonded rows' contact forces are carried
    by the walls (:class:`ForceWall` ``row_ids``)."""
    wl = info["walls"]
    shear = simple_shear(info, loading)
    sides = [c for c in shear if isinstance(c, RotatingWall)]
    v = 0.5 * loading["strain_rate"] * info["width0"]
    t0, t1 = loading["t0"], loading["t1"]
    ext = [DisplacementWall("left_extension", wl["left"][0], 0, -v, t0, t1),
           DisplacementWall("right_extension", wl["right"][0], 0, v, t0, t1)]
    rows = info.get("rows", {})
    force = [ForceWall(name, wl[name][0], 1, sign, loading["confining_force"], 0.0, t0,
                       row_ids=tuple(rows.get(f"{name}_row", ())))
             for name, sign in (("bottom", 1.0), ("top", -1.0))]
    # order: shear and extension velocities first, then the rows (they copy the walls'
    # velocities) and the turning side walls (they read the shear walls' velocities)
    return [*[c for c in shear if not isinstance(c, RotatingWall)], *ext, *force, *sides]
