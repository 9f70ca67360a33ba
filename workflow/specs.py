"""Config validation and scene-spec resolution (pure Python; used by the Snakefile and tests).

resolved spec = base  <-  presets[preset]  <-  variants[variant]   (deep merge, right wins)
plus ``scene``, ``variant``, ``preset``, ``family`` and the packing id.
"""

from __future__ import annotations

import copy
import math
import os
from pathlib import Path

import yaml
from jsonschema import Draft202012Validator

SCHEMA = Path(__file__).resolve().parent / "schemas" / "config.schema.yaml"

# every key a resolved spec must have, checked after merging (the schema checks types/ranges)
REQUIRED = {
    "packing": ["width", "height", "r_min", "r_max"],
    "material": ["young", "poisson", "density", "cohesion", "tan_phi", "bond_detection_factor"],
    "loading": ["strain_rate", "t0", "t1"],
    "run": [
        "steps",
        "dt_factor",
        "newton_damping",
        "record_every",
        "events_every",
        "snapshot_every",
        "vtk_every",
        "checkpoint_every",
        "keep_checkpoints",
        "progress_seconds",
        "max_steps",
        "max_wall_s",
    ],
    "guards": ["max_speed"],
}


# families whose scenes need other keys than the bonded-compression ones above
_RUN_GUARDS = {"run": REQUIRED["run"], "guards": REQUIRED["guards"]}
REQUIRED_BY_FAMILY = {
    "bonded_biaxial": {**REQUIRED, "loading": REQUIRED["loading"] + ["confining_stress"]},
    "viscous_pure_shear": {
        "packing": REQUIRED["packing"],
        "material": ["young", "density", "stiffness", "viscosity"],
        "loading": ["strain_rate", "t0", "t1", "confining_stress"],
        **_RUN_GUARDS,
    },
}


def required_keys(family: str) -> dict:
    return REQUIRED_BY_FAMILY.get(family, REQUIRED)


def scene_dt(spec: dict) -> float:
    """Time step of the matrix scenes: dt_factor x r_min sqrt(density / stiffness) (the
    P-wave step of the smallest disc), known before the run so steps can follow from strain."""
    m = spec["material"]
    k = m.get("stiffness", m["young"])
    return spec["run"]["dt_factor"] * spec["packing"]["r_min"] * math.sqrt(m["density"] / k)


def derive_steps(spec: dict) -> None:
    """With ``loading.final_strain``: run.steps = (t0 + t1)/2 + final_strain / (rate dt), the
    thesis's nt formula (the ramp costs half its length)."""
    ld = spec["loading"]
    if "final_strain" in ld:
        dt = scene_dt(spec)
        spec["run"]["steps"] = int(math.ceil(0.5 * (ld["t0"] + ld["t1"])
                                             + ld["final_strain"] / (ld["strain_rate"] * dt)))


class ConfigError(ValueError):
    """Bad configuration: the message names the key and the allowed range."""


def _describe(schema: dict) -> str:
    parts = []
    if "enum" in schema:
        parts.append(f"one of {schema['enum']}")
    for k, txt in (
        ("minimum", ">= {}"),
        ("exclusiveMinimum", "> {}"),
        ("maximum", "<= {}"),
        ("exclusiveMaximum", "< {}"),
    ):
        if k in schema:
            parts.append(txt.format(schema[k]))
    if "type" in schema:
        parts.append(f"type {schema['type']}")
    return ", ".join(parts)


def load_schema() -> dict:
    return yaml.safe_load(SCHEMA.read_text())


def validate_config(config: dict) -> None:
    """Raise ConfigError listing every violation as ``key.path = value: allowed ...``."""
    schema = load_schema()
    v = Draft202012Validator(schema)
    msgs = []
    for err in sorted(v.iter_errors(config), key=lambda e: list(e.absolute_path)):
        key = ".".join(str(p) for p in err.absolute_path) or "<top level>"
        sub = err.schema if isinstance(err.schema, dict) else {}
        if "$ref" in sub:
            ref = sub["$ref"].split("/")[-1]
            sub = schema["$defs"].get(ref, sub)
        if err.validator == "additionalProperties":
            allowed = sorted(err.schema.get("properties", {}))
            msgs.append(f"{key}: {err.message}" + (f"; allowed keys: {allowed}" if allowed else ""))
        else:
            rng = _describe(sub)
            msgs.append(
                f"{key} = {err.instance!r}: {err.message}" + (f" (allowed: {rng})" if rng else "")
            )
    if msgs:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(msgs))
    for name in config["scenes"]:
        for variant in config["scenes"][name]["variants"]:
            for preset in ("smoke", "quick", "paper"):
                resolve(config, name, variant, preset)


def deep_merge(a: dict, b: dict) -> dict:
    out = copy.deepcopy(a)
    for k, v in (b or {}).items():
        out[k] = (
            deep_merge(out[k], v)
            if isinstance(v, dict) and isinstance(out.get(k), dict)
            else copy.deepcopy(v)
        )
    return out


def packing_id(p: dict, seed: int) -> str:
    """Cache key of a packing: its geometry and seed (same id -> same file, reused)."""
    return f"w{p['width']:g}_h{p['height']:g}_r{p['r_min']:g}-{p['r_max']:g}_s{seed}"


def resolve(config: dict, scene: str, variant: str, preset: str | None = None) -> dict:
    """The full spec of one run; raises ConfigError on missing keys or inconsistent values."""
    preset = preset or config["preset"]
    sc = config["scenes"][scene]
    spec = deep_merge(sc["base"], sc.get("presets", {}).get(preset, {}))
    spec = deep_merge(spec, sc["variants"][variant])
    where = f"scenes.{scene} (variant {variant}, preset {preset})"
    for block, keys in required_keys(sc["family"]).items():
        for k in keys:
            if k not in spec.get(block, {}):
                raise ConfigError(f"{where}: missing key {block}.{k}")
    derive_steps(spec)
    p = spec["packing"]
    if p["r_min"] > p["r_max"]:
        raise ConfigError(
            f"{where}: packing.r_min = {p['r_min']} must be <= packing.r_max = {p['r_max']}"
        )
    if 4 * p["r_max"] > min(p["width"], p["height"]):
        raise ConfigError(
            f"{where}: packing.width and height must be >= 4 r_max = {4 * p['r_max']}"
        )
    est = (
        0.8
        * p["width"]
        * p["height"]
        / (math.pi * (p["r_min"] ** 2 + p["r_min"] * p["r_max"] + p["r_max"] ** 2) / 3)
    )
    if est < 10:
        raise ConfigError(
            f"{where}: the packing would hold ~{est:.0f} particles (< 10); "
            "enlarge packing.width/height"
        )
    if "n_particles" in p and est < p["n_particles"]:
        raise ConfigError(
            f"{where}: packing of {p['width']} x {p['height']} holds ~{est:.0f} particles "
            f"< packing.n_particles = {p['n_particles']}"
        )
    ld = spec["loading"]
    if ld["t1"] < ld["t0"]:
        raise ConfigError(f"{where}: loading.t1 = {ld['t1']} must be >= loading.t0 = {ld['t0']}")
    if spec["run"]["steps"] > spec["run"]["max_steps"]:
        raise ConfigError(
            f"{where}: run.steps = {spec['run']['steps']} exceeds "
            f"run.max_steps = {spec['run']['max_steps']}"
        )
    seed = int(spec.get("seed", 1))
    spec.update(
        {
            "scene": scene,
            "variant": variant,
            "preset": preset,
            "family": sc["family"],
            "seed": seed,
            "packing_id": packing_id(p, seed),
        }
    )
    return spec


def setup_environment(root: Path) -> None:
    """Environment every job inherits: the repository on PYTHONPATH (analysis/, sph_plugin/),
    a project numba cache, and passive OpenMP waiting (busy-waiting threads made 2-thread runs
    3-5x slower on 2-core machines)."""
    env = os.environ
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(root), env.get("PYTHONPATH", "")) if p)
    env.setdefault("NUMBA_CACHE_DIR", str(Path(root) / ".numba_cache"))
    env["OMP_WAIT_POLICY"] = "PASSIVE"


def variant_files(config: dict, scene: str, pattern: str) -> list[str]:
    """``pattern`` formatted with scene and each variant of the scene, in config order."""
    return [pattern.format(scene=scene, variant=v) for v in config["scenes"][scene]["variants"]]


def figure_scenes(config: dict, family: str) -> dict[str, str]:
    """figure name -> scene, for the scenes of ``family`` that name a figure."""
    return {
        sc["figure"]: s
        for s, sc in config["scenes"].items()
        if sc["family"] == family and "figure" in sc
    }
