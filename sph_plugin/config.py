"""Configuration of an SPH run: domain, kernel, fluid model, formulations, step control, guards."""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field

import numpy as np

from .guards import GuardConfig
from .timestep import TimestepControl

#: largest accepted particle-shifting coefficient A (Sun et al. 2017 use A = 2 in our units)
SHIFT_MAX = 10.0


def _is_real(x) -> bool:
    """A real number that is not a bool (True would silently mean 1)."""
    return isinstance(x, numbers.Real) and not isinstance(x, bool | np.bool_)


@dataclass(frozen=True)
class Domain:
    """Axis-aligned domain [lo, hi] [m]; ``periodic[d]`` makes direction d periodic."""

    lo: tuple[float, ...]
    hi: tuple[float, ...]
    periodic: tuple[bool, ...]

    @property
    def dim(self) -> int:
        return len(self.lo)


@dataclass(frozen=True)
class SPHConfig:
    """Everything the solver needs besides the particles.

    Attributes:
        domain: the Domain.
        h: smoothing length [m] (the thesis and Morris 1997 use h = particle spacing with the
            quintic kernel).
        c0: reference sound speed [m/s]; choose ~10 x the largest flow speed (and
            > sqrt(|g| depth) for free surfaces) so density varies by ~1 %.
        rho0: reference density [kg/m^3] (1000 in the thesis).
        gamma: Tait exponent (7, eq. 5-26). B = c0^2 rho0 / gamma.
        background_pressure: p_b [Pa] added to the Tait pressure (0 = thesis).
        pressure_floor: the fluid pressure is not taken below this [Pa] (-inf = no floor).
            0 lets a fluid cavitate instead of carrying tension: with the DEM-type coupling of
            ch. 6.4/6.5 the fluid next to rock is an SPH free surface, and a pressure wave
            reflected there turned into tension, clumping and a -20 % density (the
            ch6_hydrofrac smoke notch, issue 14); tension is not physical there either (a
            hydraulic fracture's tip region is a fluid lag at ~zero pressure).
        kernel: 'quintic' (thesis), 'cubic' or 'wendland_c2'.
        density: 'continuity' (eq. 5-14, thesis) or 'summation' (eq. 5-12).
        viscosity: 'morris' (Morris et al. 1997), 'full' (Morris + two-loop transposed-gradient
            term: div(2 mu D), transmits the full Newtonian stress at boundaries; see
            equations.py), 'strain_rate' (thesis 5-16/5-17) or 'none'.
        av_alpha, av_beta: Monaghan artificial viscosity (5-19), 0 = off.
        xsph_eps: XSPH factor (5-28), 0 = off.
        body_force: acceleration on fluid particles [m/s^2], length d (gravity or a driving force).
        boundary_pressure: 'extrapolated' (Adami et al. 2012) or 'continuity' (boundary particles
            integrate their own density like fluid particles).
        boundary_velocity: 'noslip' (ghost velocity 2 v_w - <v_fluid>) or 'wall' (the wall
            velocity itself) in the viscous terms.
        lj_d: Lennard-Jones strength D [m^2/s^2] of eq. 5-25 (0 = off); lj_r0: its cut-off r0 [m]
            (~ the particle spacing).
        shift_coefficient: particle shifting strength A (dimensionless; 0 = off, allowed
            [0, 10]). Fluid particles are advected with ``v + dv_shift``, ``dv_shift = -A U r_s
            sum_j 2 m_j/(rho_i + rho_j) [1 + 0.2 (W_ij/W(dx))^4] grad_i W_ij`` (Sun et al. 2017's
            delta+ shifting with D = A U r_s, r_s the kernel support; their value is A = 2), so
            particles drift from crowded to sparse places by a fraction of the distance they
            flow; see ``equations.py`` and the README for the choice.
        shift_speed: the flow speed scale U [m/s] of the shifting (e.g. the lid or wall
            speed); required (> 0) when shift_coefficient > 0.
        skin_fraction: Verlet skin as a fraction of the kernel support (0 = rebuild the cell
            search at every force evaluation); the result does not depend on it.
        timestep: TimestepControl (safety factors).
        guards: GuardConfig.
    """

    domain: Domain
    h: float
    c0: float
    rho0: float = 1000.0
    gamma: float = 7.0
    background_pressure: float = 0.0
    pressure_floor: float = -math.inf
    kernel: str = "quintic"
    density: str = "continuity"
    viscosity: str = "morris"
    av_alpha: float = 0.0
    av_beta: float = 0.0
    xsph_eps: float = 0.0
    body_force: tuple[float, ...] = ()
    boundary_pressure: str = "extrapolated"
    boundary_velocity: str = "noslip"
    lj_d: float = 0.0
    lj_r0: float = 0.0
    shift_coefficient: float = 0.0
    shift_speed: float = 0.0
    skin_fraction: float = 0.2
    timestep: TimestepControl = field(default_factory=TimestepControl)
    guards: GuardConfig = field(default_factory=GuardConfig)

    def __post_init__(self):
        if self.density not in ("continuity", "summation"):
            raise ValueError("density must be 'continuity' or 'summation'")
        if self.viscosity not in ("morris", "full", "strain_rate", "none"):
            raise ValueError("viscosity must be 'morris', 'full', 'strain_rate' or 'none'")
        if self.boundary_pressure not in ("extrapolated", "continuity"):
            raise ValueError("boundary_pressure must be 'extrapolated' or 'continuity'")
        if self.boundary_velocity not in ("noslip", "wall"):
            raise ValueError("boundary_velocity must be 'noslip' or 'wall'")
        if not (self.h > 0 and self.c0 > 0 and self.rho0 > 0):
            raise ValueError("h, c0 and rho0 must be positive")
        if self.body_force and len(self.body_force) != self.domain.dim:
            raise ValueError("body_force needs one component per dimension")
        if self.lj_d > 0 and not self.lj_r0 > 0:
            raise ValueError("lj_r0 must be positive when lj_d > 0")
        if not math.isfinite(self.c0):
            raise ValueError("c0 must be finite")
        a = self.shift_coefficient
        if not (_is_real(a) and math.isfinite(a) and 0.0 <= a <= SHIFT_MAX):
            raise ValueError(f"shift_coefficient must be a number in [0, {SHIFT_MAX:g}] "
                             f"(0 = no particle shifting), got {a!r}")
        u = self.shift_speed
        if not (_is_real(u) and math.isfinite(u) and u >= 0.0):
            raise ValueError(f"shift_speed must be a finite number >= 0 [m/s], got {u!r}")
        if a > 0.0 and not u > 0.0:
            raise ValueError("shift_speed must be > 0 [m/s] (the flow speed scale U of the "
                             f"shifting) when shift_coefficient > 0, got {u!r}")

    @property
    def shifting(self) -> bool:
        """True when particle shifting is on."""
        return self.shift_coefficient > 0.0

    @property
    def tait_b(self) -> float:
        """B = c0^2 rho0 / gamma [Pa]."""
        return self.c0 * self.c0 * self.rho0 / self.gamma
