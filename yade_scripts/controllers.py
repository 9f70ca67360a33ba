"""Boundary controllers: one implementation used by every scene (model units).

A controller is called once per step, between ``O.step()`` calls, with the step about to run.
Walls are YADE ``Box`` bodies; a wall's *axis* (0 = x, 1 = y) is its normal direction.

- :class:`DisplacementWall` moves a kinematic wall at velocity ``v(step)``: zero before ``t0``,
  ramped linearly to ``velocity`` between steps ``t0`` and ``t1`` (the thesis's ramp), constant
  after.
- :class:`ForceWall` is a dynamic wall that moves only along its normal under the particle
  forces plus an applied force ``F = force + force_per_length * current_length`` (the thesis's
  ``f * length``), ramped in over ``[0, ramp_steps]``.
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
    """Kinematic wall moving along ``axis`` at ``velocity`` (length / time) after a ramp."""

    name: str
    body_id: int
    axis: int
    velocity: float
    t0: int = 0
    t1: int = 0

    def target_velocity(self, step: int) -> float:
        return self.velocity * ramp(step, self.t0, self.t1)

    def apply(self, O, step: int) -> None:
        v = [0.0, 0.0, 0.0]
        v[self.axis] = self.target_velocity(step)
        O.bodies[self.body_id].state.vel = v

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

    def requested_force(self, O, step: int) -> float:
        f = self.force
        if self.force_per_length and self.length_ids is not None:
            a, b = self.length_ids
            length = abs(O.bodies[a].state.pos[self.length_axis]
                         - O.bodies[b].state.pos[self.length_axis])
            f += self.force_per_length * length
        return f * ramp(step, 0, self.ramp_steps)

    def apply(self, O, step: int) -> None:
        f = [0.0, 0.0, 0.0]
        # the wall faces +axis (normal_sign = +1) when particles lie on its + side: push it there
        f[self.axis] = self.normal_sign * self.requested_force(O, step)
        O.forces.setPermF(self.body_id, f)


def make_wall(O, center, half_extents, material, dynamic: bool, axis: int, mass: float = 1.0):
    """A Box wall; a dynamic one is free only along ``axis`` and needs mass and inertia
    (zero inertia gave NaN, ../shared/docs/esys-to-yade.md)."""
    from yade import utils

    b = utils.box(center=center, extents=half_extents, fixed=not dynamic, material=material)
    if dynamic:
        b.state.mass = mass
        b.state.inertia = (mass, mass, mass)
        b.state.blockedDOFs = "".join(c for i, c in enumerate("xyz") if i != axis) + "XYZ"
    return O.bodies.append(b)
