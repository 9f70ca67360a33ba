"""The scene-family registry: what a family is, and the one place families are found.

A family is a :class:`Family` instance defined at module level in a module of the ``scenes``
package; :func:`families` imports every module of the package once and collects them, so
adding a family is its module, its config, its rules and scripts, nothing else. The workflow's
schema (the ``family`` enum) and its required-key checks are read from here.

Family modules import YADE and the SPH code lazily (inside functions), so the registry can be
loaded by the workflow at parse time without either.
"""

from __future__ import annotations

import importlib
import pkgutil
from collections.abc import Callable
from dataclasses import dataclass, field


class ConfigError(ValueError):
    """Bad configuration: the message names the key and the allowed range."""


# the run keys every family that the runner drives needs
RUN_KEYS = ("steps", "dt_factor", "newton_damping", "record_every", "events_every",
            "snapshot_every", "vtk_every", "checkpoint_every", "keep_checkpoints",
            "progress_seconds", "max_steps", "max_wall_s")
PACKING_KEYS = ("width", "height", "r_min", "r_max")
BONDED_KEYS = ("young", "poisson", "density", "cohesion", "tan_phi", "bond_detection_factor")


@dataclass(frozen=True)
class Family:
    """How one kind of scene is built and driven (model units in every spec).

    - ``build(spec, O, packing) -> info``: materials, bodies and engines; returns a JSON-able
      dict (body ids of walls and particles, tags, domain box) saved with every checkpoint;
    - ``attach(spec, info) -> controllers``: the Python-side controllers, on a fresh start and
      after loading a checkpoint;
    - ``hooks(spec, info, O) -> list``: per-step Python hooks (``apply(O, step)``, ``rebind``);
    - ``stepper(spec, info, O)``: an object whose ``step()`` replaces ``O.step()`` (coupled
      scenes), with ``save``/``load`` of its own state and ``meta()`` for meta.json;
    - ``required``: block -> keys a resolved spec must hold;
    - ``derive(spec)``: fills derived values (``run.steps``) before the checks;
    - ``check(spec, where)``: raises :class:`ConfigError` on inconsistent values;
    - ``uses_packing``: the scene is built on a packing (``packing.*`` keys, a packing job);
    - ``checks_own_steps``: the runner, not resolution, refuses a step budget over max_steps;
    - ``continue_state(spec, O, info) -> info``: a second stage (``continue_from``): ``O`` holds
      the first stage's final state (``O.load``) and ``info`` its info; sets up this stage's
      boundaries (walls, rows) and returns the new info (with ``step0``, ``time0``).
    """

    name: str
    build: Callable
    attach: Callable
    required: dict
    hooks: Callable | None = None
    stepper: Callable | None = None
    derive: Callable | None = None
    check: Callable | None = None
    uses_packing: bool = True
    checks_own_steps: bool = False
    continue_state: Callable | None = None
    doc: str = field(default="", compare=False)


_FAMILIES: dict[str, Family] = {}


def families() -> dict[str, Family]:
    """name -> Family of every family defined in a module of the ``scenes`` package."""
    if not _FAMILIES:
        import scenes

        for mod in sorted(m.name for m in pkgutil.iter_modules(scenes.__path__)):
            module = importlib.import_module(f"scenes.{mod}")
            for obj in vars(module).values():
                if isinstance(obj, Family):
                    if obj.name in _FAMILIES and _FAMILIES[obj.name] is not obj:
                        raise RuntimeError(f"scene family {obj.name!r} defined twice "
                                           f"(scenes.{mod})")
                    _FAMILIES[obj.name] = obj
    return _FAMILIES


def family(name: str) -> Family:
    fams = families()
    if name not in fams:
        raise ConfigError(f"family = {name!r}: allowed {sorted(fams)}")
    return fams[name]
