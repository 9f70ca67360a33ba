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


# chapter 6.3 (issue 5): SPH block in DEM boundary layers; no packing (the SPH lattice is built
# by the family), steps follow from the SPH time step (sph_pure_shear_plan)
REQUIRED_BY_FAMILY["sph_pure_shear"] = {
    "block": ["width", "nx", "ny", "layers", "h_over_dx"],
    "fluid": ["viscosity", "bulk_over_stress", "viscosity_model", "dt_factor"],
    "loading": ["differential_stress", "mean_stress", "rate_factor", "ramp_strain",
                "final_strain", "filter_steps"],
    "run": [k for k in REQUIRED["run"] if k not in ("dt_factor", "newton_damping")],
    "guards": REQUIRED["guards"],
}
# chapter 7 (issue 6): brittle bonded layer in the quasi-viscous matrix (scenes_ch7.py)
REQUIRED_BY_FAMILY["boudinage_pure_shear"] = {
    **REQUIRED,
    "geometry": ["dip", "thickness", "ends"],
    "material": REQUIRED["material"] + ["stiffness", "viscosity"],
    "loading": ["strain_rate", "t0", "t1", "confining_stress", "final_strain"],
}
# families whose step budget the runner checks itself (refusal with the estimated steps)
RUNNER_CHECKS_STEPS = {"sph_pure_shear"}


def required_keys(family: str) -> dict:
    return REQUIRED_BY_FAMILY.get(family, REQUIRED)


# largest YADE step of the ch. 6.3 boundary particles, in units of rho h^2 / mu: YADE integrates
# their viscous coupling to the fluid explicitly with k dt (multi-rate). Measured on the quick
# block (dt = 0.125 rho h^2/mu): k dt = 0.25 and 0.5 ran, 0.75 and 1.0 diverged within 100 steps.
DT_DEM_MAX_VISCOUS = 0.5


def sph_pure_shear_plan(spec: dict) -> dict:
    """Physical parameters, time step and step count of a chapter-6.3 pure-shear run (SI).

    Block: nx x ny fluid particles on a triangular lattice (spacing dx = width / nx, row
    distance dy = dx sqrt(3)/2), height ny dy. Expected rates (incompressible plane strain,
    sigma_diff = 4 mu |d eps_yy/dt| = 2 mu d(eps_xx - eps_yy)/dt): rate_yy = sigma_diff/(4 mu).
    Density: ``fluid.density`` [kg/m^3] if given (1000 = the thesis, no scaling), else density
    (mass) scaling to the block Reynolds number ``fluid.reynolds`` = rho rate_yy W H / mu.
    Sound speed from the bulk modulus K = rho c0^2 = bulk_over_stress x the largest stress in
    the block, max(sigma_diff, mean_stress + sigma_diff/2) (density varies by
    ~1/bulk_over_stress). The absolute pressure counts, not only the differential stress: the
    mean stress is carried as background pressure, and a particle whose kernel is not filled
    (the corners, where two boundary groups meet) feels a net force ~ p/rho that its density
    change p/K must balance. With K = 100 sigma_diff, mean stress 25 sigma_diff (quick case
    mu1000_s40) gave p/K = 0.25 and the bottom-left corner particle lost 20 % of its density
    (the guard stopped the run at eps = 0.098); with this K, 0.9 %.
    dt = dt_factor x min(CFL 0.25 h/(c0 + u), viscous 0.125 h^2 rho/mu): the limits of
    sph_plugin.timestep (Morris 1997), checked against it by the family. Steps: the ramp
    costs half its length, then final_strain of eps_xx - eps_yy at 2 rate_yy.
    Coupling interval k = ``fluid.coupling_interval`` (default 1; integer >= 1, ConfigError
    otherwise): k fluid steps dt per YADE step k dt. ``steps`` counts YADE steps (= the
    runner's run.steps, coupling intervals), ``fluid_steps`` = k x steps the fluid steps.
    """
    b, f, ld = spec["block"], spec["fluid"], spec["loading"]
    width = float(b["width"])
    dx = width / b["nx"]
    dy = dx * math.sqrt(3.0) / 2.0
    height = b["ny"] * dy
    h = b["h_over_dx"] * dx
    mu = float(f["viscosity"])
    sd = float(ld["differential_stress"])
    rate_yy = sd / (4.0 * mu)
    if "density" in f:
        rho = float(f["density"])
        scaling = "none" if rho == 1000.0 else "fixed"
    else:
        rho = f["reynolds"] * mu / (rate_yy * width * height)
        scaling = "reynolds"
    bulk = f["bulk_over_stress"] * max(sd, float(ld["mean_stress"]) + 0.5 * sd)
    c0 = math.sqrt(bulk / rho)
    u = rate_yy * max(width, height)
    lim = {"cfl": 0.25 * h / (c0 + u), "viscous": 0.125 * h * h * rho / mu}
    crit = min(lim, key=lim.get)
    dt = f["dt_factor"] * lim[crit]
    t_end = (ld["final_strain"] + 0.5 * ld["ramp_strain"]) / (2.0 * rate_yy)
    k = f.get("coupling_interval", 1)
    if isinstance(k, bool) or not isinstance(k, int) or k < 1:
        raise ConfigError(f"fluid.coupling_interval = {k!r}: must be an integer >= 1 (fluid "
                          "sub-steps per YADE step)")
    steps = int(math.ceil(t_end / (k * dt)))
    return {
        "dx": dx, "dy": dy, "width": width, "height": height, "h": h, "rho": rho,
        "scaling": scaling, "reynolds": rho * rate_yy * width * height / mu, "c0": c0,
        "bulk_modulus": bulk, "rate_yy": rate_yy, "flow_speed": u, "dt": dt,
        "dt_criterion": crit, "dt_limits": lim, "t_end": t_end,
        "interval": k, "dt_dem": k * dt, "dt_dem_max": DT_DEM_MAX_VISCOUS * h * h * rho / mu,
        "steps": steps, "fluid_steps": k * steps,
        "ramp_steps": int(math.ceil(ld["ramp_strain"] / (2.0 * rate_yy) / dt)),
    }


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
    if "block" in spec and "fluid" in spec:
        spec["run"]["steps"] = sph_pure_shear_plan(spec)["steps"]
        return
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
    for name, sc in config["scenes"].items():
        for preset, names in sc.get("preset_variants", {}).items():
            unknown = [v for v in names if v not in sc["variants"]]
            if unknown:
                raise ConfigError(f"scenes.{name}.preset_variants.{preset}: unknown variants "
                                  f"{unknown}")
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
    if sc["family"] == "boudinage_pure_shear":
        check_ch7_matrix(spec, where)
    if "packing" not in required_keys(sc["family"]):
        return _finish(spec, scene, variant, preset, sc["family"], None, where)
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
    return _finish(spec, scene, variant, preset, sc["family"],
                   packing_id(p, int(spec.get("seed", 1))), where)


def check_ch7_matrix(spec: dict, where: str) -> None:
    """Chapter 7 matrix types (yade_scripts/scenes_ch7.py): elastic and double need the
    elastic matrix's bond cohesion; double needs a band thicker than the layer."""
    m, g = spec["material"], spec["geometry"]
    kind = m.get("matrix", "ductile")
    if kind in ("elastic", "double") and "matrix_cohesion" not in m:
        raise ConfigError(f"{where}: material.matrix = {kind} needs material.matrix_cohesion "
                          "(>= 0, the elastic matrix's micro cohesion)")
    if kind == "double" and not g.get("band_thickness", 0) > g["thickness"]:
        raise ConfigError(f"{where}: material.matrix = double needs geometry.band_thickness "
                          f"> geometry.thickness = {g['thickness']} (got "
                          f"{g.get('band_thickness')})")


def _finish(spec, scene, variant, preset, family, pid, where) -> dict:
    if family not in RUNNER_CHECKS_STEPS and spec["run"]["steps"] > spec["run"]["max_steps"]:
        raise ConfigError(
            f"{where}: run.steps = {spec['run']['steps']} exceeds "
            f"run.max_steps = {spec['run']['max_steps']}"
        )
    spec.update(
        {
            "scene": scene,
            "variant": variant,
            "preset": preset,
            "family": family,
            "seed": int(spec.get("seed", 1)),
            "packing_id": pid,
        }
    )
    return spec


def preset_variants(config: dict, scene: str, preset: str) -> list[str]:
    """The variants a preset runs: ``preset_variants[preset]`` of the scene if listed, else all
    (in config order)."""
    sc = config["scenes"][scene]
    names = sc.get("preset_variants", {}).get(preset)
    return list(sc["variants"]) if names is None else list(names)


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


# where the runs of the chosen preset live: results/runs/<preset>/<scene>/<variant>/ (set by the
# Snakefile). The preset is part of the path so that runs of another preset are neither
# overwritten nor re-run when the preset changes.
RUN_ROOT = "results/runs/quick"


def run_root(preset: str) -> str:
    """``results/runs/<preset>``, made the root of :func:`family_run_files` and
    :func:`scene_run_files`."""
    global RUN_ROOT
    RUN_ROOT = f"results/runs/{preset}"
    return RUN_ROOT


def migrate_flat_runs(root: Path, presets=("smoke", "quick", "paper")) -> list[str]:
    """Move run directories of the former layout, ``results/runs/<scene>/<variant>/``, to
    ``results/runs/<preset>/<scene>/<variant>/`` (the preset read from their spec.json), so
    that runs made before the preset was part of the path are kept, not re-run. A directory
    whose target exists, or without a readable spec, is left where it is. Returns what moved."""
    import json
    import shutil

    runs, moved = Path(root) / "results" / "runs", []
    if not runs.is_dir():
        return moved
    for spec_path in sorted(runs.glob("*/*/spec.json")):
        run = spec_path.parent
        if run.parent.name in presets:  # already results/runs/<preset>/<scene>/...
            continue
        try:
            preset = json.loads(spec_path.read_text())["preset"]
        except (OSError, ValueError, KeyError):
            continue
        target = runs / preset / run.parent.name / run.name
        if preset not in presets or target.exists():
            continue
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.move(str(run), str(target))
        moved.append(f"{run.relative_to(root)} -> {target.relative_to(root)}")
    for scene_dir in runs.iterdir():  # the emptied scene directories
        if scene_dir.name not in presets and scene_dir.is_dir() and not any(scene_dir.iterdir()):
            scene_dir.rmdir()
    return moved


def venv_python() -> str:
    """``<sys.prefix>/bin/python3.<minor>`` if it exists (the venv's own versioned name), else
    ``sys.executable``: one spelling of the interpreter whatever name started this process."""
    import sys

    versioned = Path(sys.prefix) / "bin" / f"python{sys.version_info[0]}.{sys.version_info[1]}"
    return str(versioned) if versioned.exists() else sys.executable


def run_path(name: str) -> str:
    """``results/runs/<preset>/{scene}/{variant}/<name>``, with the wildcards, for rules."""
    return f"{RUN_ROOT}/{{scene}}/{{variant}}/{name}"


def family_run_files(runs: dict, family: str, name: str) -> list[str]:
    """``results/runs/<preset>/<scene>/<variant>/<name>`` of every resolved run of ``family``."""
    return [f"{RUN_ROOT}/{s}/{v}/{name}" for (s, v), spec in runs.items()
            if spec["family"] == family]


def scene_run_files(scene: str, variants, name: str) -> list[str]:
    """``results/runs/<preset>/<scene>/<variant>/<name>`` for the given variants."""
    return [f"{RUN_ROOT}/{scene}/{v}/{name}" for v in variants]


# chapter 7 figures (issue 6): structure-type variant shown by Figs 7-6..7-8, cohesion prefix of
# the rotation variants of Figs 7-20/7-21
CH7_EVOLUTION = {"06": "c0.1_f0.015", "07": "c0.1_f0.01", "08": "c0.15_f0.01"}
CH7_ROTATION = {"20": "c0.01_", "21": "c0.015_"}
CH7_STATES = {"09": "ch7_large", "12": "ch7_confining", "14": "ch7_double",
              "18": "ch7_rotation", "19": "ch7_elastic"}
# ch7_fidelity variant -> the quick run it is compared with (issue 6 item 5)
CH7_FIDELITY = {"c0.1_f0.015": "ch7_structure/c0.1_f0.015",
                "c0.15_f0.01": "ch7_structure/c0.15_f0.01",
                "c0.01_f0.01": "ch7_rotation/c0.01_d10.s1"}
