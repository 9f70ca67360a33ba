"""Shared plotting helpers of the chapter-8 figure scripts (thin: no analysis here; discs drawn
by the chapter-7 helper)."""

import json
from pathlib import Path

from scenes.ch8 import layer_angle
from workflow.scripts.ch7.common import draw_state as _draw_state
from workflow.scripts.ch7.common import plt, snapshot  # noqa: F401 - re-exported


def run_dir(path) -> Path:
    return Path(path).parent


def spec_of(path) -> dict:
    return json.loads((run_dir(path) / "spec.json").read_text())


def draw_state(ax, snap, spec, title=None):
    """Discs (matrix grey, layer / block coloured by bonded block; ch. 7's helper, which orders
    blocks along -dip: given the ch. 8 layer direction)."""
    return _draw_state(ax, snap, {"geometry": {"dip": -layer_angle(spec)}}, title)


def caption(spec) -> str:
    """The run parameters a figure's caption states."""
    g, m, ld = spec["geometry"], spec["material"], spec["loading"]
    a = ld.get("applied", {})
    parts = [f"{spec['preset']}: {spec['packing']['width']:g} x {spec['packing']['height']:g}",
             f"setup {g.get('setup', 'layer')}", f"mode {ld.get('mode', 'simple')}"]
    if g.get("setup", "layer") == "layer":
        parts.append(f"dip {g['dip']:g} ({g.get('dip_direction', 'left')}), layer "
                     f"{g['thickness']:g} thick, c = {m['cohesion']:g}")
    if g.get("setup") == "block":
        parts.append(f"block {g['block_width']:g} x R")
    if "shear_rate" in a:
        parts.append(f"shear rate {a['shear_rate']:.3g}/time")
    if "strain_rate" in a:
        parts.append(f"extension rate {a['strain_rate']:.3g}/time")
    parts.append(f"speedup {ld.get('speedup', 1):g}, layer scale {m.get('layer_scale', 1):g}")
    return ", ".join(parts)
