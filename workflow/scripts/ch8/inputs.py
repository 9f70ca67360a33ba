"""Input paths of the chapter-8 rules (workflow/rules/ch8.smk): kept out of the rule file
(snakemake --lint: no functions in rule files)."""

from __future__ import annotations

from workflow.specs import preset_variants

VERIFY = ["ch8_verify_simple", "ch8_verify_subsimple", "ch8_verify_subsimple_pl"]
BLOCK = ["ch8_jeffery"]
LAYER = ["ch8_layer", "ch8_rate", "ch8_indip", "ch8_subsimple", "ch8_pure_stage",
         "ch8_two_stage", "ch8_one_stage", "ch8_simple_stage"]
SCENES = VERIFY + BLOCK + LAYER
# the verification loaded slower, for the speed-accuracy table (workflow/rules/speed_accuracy.smk):
# analysed like a verification run, not one of the chapter's scenes (claims, cost, figures)
FIDELITY = ["ch8_fidelity_simple"]
KIND = {**{s: "verification" for s in VERIFY + FIDELITY}, **{s: "block" for s in BLOCK},
        **{s: "layer" for s in LAYER}}


class Ch8Inputs:
    """The chapter's runs at one preset: ``variants[scene]``, table and run paths, the first
    stage of a continued run."""

    def __init__(self, config: dict, preset: str, runs: dict, run_root: str):
        self.runs, self.root = runs, run_root
        self.variants = {s: preset_variants(config, s, preset) for s in SCENES}
        self.continued = sorted({s for (s, v), sp in runs.items()
                                 if s in SCENES and sp.get("continue_from")})

    @staticmethod
    def table(scene: str, variant: str, name: str) -> str:
        return f"results/tables/ch8/{scene}/{variant}/{name}"

    def tables(self, name: str, scenes=SCENES) -> list[str]:
        return [self.table(s, v, name) for s in scenes for v in self.variants[s]]

    def metas(self, scene: str, pred=lambda v: True) -> list[str]:
        return [f"{self.root}/{scene}/{v}/meta.json" for v in self.variants[scene] if pred(v)]

    def first_stage(self, wc) -> str:
        """The first stage's run directory of a continued run."""
        cf = self.runs[(wc.scene, wc.variant)]["continue_from"]
        return f"{self.root}/{cf['scene']}/{cf['variant']}"

    def plot_runs(self, n: str, scenes) -> list[tuple[str, str]]:
        """Runs of a line plot: 17, 18 every seed (mean +/- std per point); 24-26 seed 1 (24:
        the strain-rate series and ch8_layer's dip-15 c = 0.005 run)."""
        runs = [(s, v) for s in scenes for v in self.variants[s]
                if n in ("17", "18") or v.endswith(".s1")]
        if n == "24":
            runs = [(s, v) for s, v in runs if s == "ch8_rate" or v.startswith("d15.c0.005")]
        return runs
