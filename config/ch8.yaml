# Chapter 8 (issue 13): boudinage under simple and sub-simple shear, DEM only, model units
# (scenes/ch8.py, family boudinage_shear). Materials are ch. 7's, taken from config/ch7.yaml
# (`material_from: ch7_structure`: its base material block, the bond model included, lies under
# ch. 8's; a change there is followed here): brittle bonded layer (micro cohesion
# `material.cohesion`, the chapter's series) in the quasi-viscous matrix. Dextral shear: top wall +x, bottom wall -x
# after the linear ramp t0..t1; the matrix discs within r_max of the top/bottom walls bonded to
# them; side walls turning about their mid-points to atan(2 shift / height).
#
# Rates: the thesis quotes "strain rates" per time step of its dt = 0.04 (appendix script:
# wall step = velocity x dt); here rates are per model time (1.6e-6 per step = 4e-5 per time).
# Its runs have nt = 450 000 steps (the text's "45 000" with "snapshots every 9000 steps, 51
# snapshots" and the quoted final strains: 1.6e-6 x 450 000 = 72 %, Table 8-3), i.e. 18 000
# model time units (`loading.duration`). The oblique-layer runs give the thesis's wall
# velocity (`shear_velocity`, each wall; 0.01 for the dip/cohesion series: the text's "0.1"
# would give gamma 12 in 450 000 steps, Fig 8-19's caption gives 104 % = 0.01 at dip 15) and the
# height it refers to (`reference_height`, the thesis model's): shear_rate = 2 v / that height.
#
# paper = the thesis's sizes (Table 8-1; homogeneous/block 600 x 250), density 1, dt 0.01
# (the thesis's 0.04 is above our critical step of the BrittleBeam bond rotation of r = 0.2
# discs, as in ch. 7), so 4x the thesis's steps. Not in the text (Table 8-2 lost), assumed:
# layer thickness 20 (ch. 7's), the cohesions of the dip series 0.003 / 0.005 / 0.01 (9.2:
# c = 0.003 pinch-and-swell in simple shear; 8.5.1: c = 0.005 drawn; 8.5.4: >= 0.01 torn).
#
# quick = 1/10 of the thesis's length (60 wide, heights Table 8-1 / 10 plus a layer 4 thick
# instead of 2: the layer keeps ~4 discs across), ~1.2k-2k discs; loading 20x faster
# (`speedup`, run 1/20 of the thesis's model time) with the layer's Young's modulus, cohesion
# and density scaled by the same factor (`material.layer_scale`): the ratios the structures
# depend on (matrix viscous stress / layer strength, / layer stiffness, layer strength /
# stiffness) stay the thesis's; what changes: the matrix's elastic stiffness is 20x larger
# relative to its viscous stress (both runs stay viscous-dominated, mu gamma_dot / k = 3e-3) and
# inertia (model-scale viscous diffusion time rho H^2 / (pi^2 mu) ~ 25 of 900 time units: the
# matrix stays at density 1; the bonded discs are mass-scaled x16 (`material.layer_density`) so
# that dt = 0.04). The verification and block runs: 25x faster (1e-3), rigid block (c = 1).
# Budget (idle 2 cores, ~2 us per particle-step measured on ch. 7 quick): ~45 min for the
# 90-odd quick runs; docs/results/ch8.md has what was measured. smoke = CI: tiny, seconds.
scenes:
  ch8_verify_simple:
    # 8.4.1, Figs 8-6 .. 8-8: simple shear of the homogeneous matrix, 1.6e-6 per step
    # (4e-5 per time) to gamma = 0.7: strain linear in time, vertical markers at 35 deg
    family: boudinage_shear
    # the material (bond model and constants, matrix) is chapter 7's, not a copy
    material_from: ch7_structure
    base:
      seed: 1
      packing: {width: 600.0, height: 250.0, r_min: 0.2, r_max: 1.0}
      geometry: {setup: matrix}
      material: {cohesion: 1.0}
      loading: {mode: simple, shear_rate: 4.0e-5, t0: 5000, t1: 10000, wall_mass: 10.0,
                final_shear_strain: 0.7}
      run: {steps: 1, dt_factor: 0.05, newton_damping: 0.0, record_every: 1000,
            events_every: 1000, snapshot_every: 36000, vtk_every: 0, checkpoint_every: 200000,
            keep_checkpoints: 1, progress_seconds: 60, max_steps: 3000000, max_wall_s: 345600}
      guards: {max_speed: 1.0}
    presets:
      smoke:
        # 20 x 10, ~180 discs, gamma 0.2 at 5e-3
        packing: {width: 20.0, height: 10.0}
        loading: {speedup: 125.0, t0: 50, t1: 100, final_shear_strain: 0.2}
        run: {dt_factor: 0.2, record_every: 50, events_every: 50, snapshot_every: 250,
              checkpoint_every: 0, progress_seconds: 5}
      quick:
        # 60 x 25 (1/10), ~1.4k discs; no bonds: density 1 at dt 0.04 (critical ~0.5)
        packing: {width: 60.0, height: 25.0}
        loading: {speedup: 25.0, t0: 250, t1: 500}
        run: {dt_factor: 0.2, record_every: 100, events_every: 100, snapshot_every: 1000,
              checkpoint_every: 0, progress_seconds: 30}
      paper: {}
    variants:
      g0.7: {}

  ch8_verify_subsimple:
    # 8.4.2, Figs 8-9 .. 8-11: sub-simple shear of the homogeneous matrix, constant force 0.001
    # on the top/bottom walls. The text: "strain rate 1.6e-6, shear strain rate 1.07e-6, final
    # strain 45 %, final shear strain 70 %" (per step), apophyses at 60 deg, Wk 0.5. The rates
    # as written (extension 1.6e-6, shear 1.07e-6) and with the two swapped (the final strains
    # 45 % / 70 % fit the swapped pair: 1.07e-6 and 1.6e-6 x 450 000 steps) are both run, to
    # gamma 0.7; no reading of the pair gives Wk 0.5 (analysis.flow.wk_readings).
    # The constant force 0.001 read as the total on each wall: at quick the walls do not
    # contract (the matrix's own pressure exceeds it) and the side walls part from it; the
    # other reading, per unit length (ch. 7's f x length), is ch8_verify_subsimple_pl.
    extends: ch8_verify_simple
    base:
      loading: {mode: sub_simple, confining_force: 0.001}
    variants:
      as_written: {loading: {strain_rate: 4.0e-5, shear_rate: 2.675e-5}}
      swapped: {loading: {strain_rate: 2.675e-5, shear_rate: 4.0e-5}}

  ch8_verify_subsimple_pl:
    # 8.4.2 with the thesis's 0.001 read per unit length (force = 0.001 x current side-wall
    # distance, on top of nothing): x the speedup at quick / smoke (the ratio of confinement
    # to the matrix's viscous stress kept; 2.5 % matrix compaction at quick)
    extends: ch8_verify_subsimple
    base:
      loading: {confining_force: 0.0, confining_stress: 0.001}
    presets:
      smoke: {loading: {confining_stress: 0.125}}
      quick: {loading: {confining_stress: 0.025}}
    variants:
      as_written: {loading: {strain_rate: 4.0e-5, shear_rate: 2.675e-5}}
      swapped: {loading: {strain_rate: 2.675e-5, shear_rate: 4.0e-5}}

  ch8_fidelity_simple:
    # Issue 16 item 4 (speed vs accuracy, ch. 8): the simple-shear verification (ch8_verify_simple
    # g0.7, its preset's speed-up) loaded 2x and 4x slower (loading.speedup / 2, / 4: 2x, 4x the
    # steps), judged against tan(alpha) = gamma (the markers' exact rotation) in
    # results/tables/speed_accuracy.csv; not part of the chapter's claims.
    extends: ch8_verify_simple
    grids:
      - name: "slow{k}"
        # paper runs the thesis's rate (speed-up 1): no slower level
        presets: [smoke, quick]
        axes:
          k: {key: loading.speedup, values: [12.5, 6.25]}
        preset_values:
          smoke: {k: [62.5]}

  ch8_jeffery:
    # 8.4.3, Figs 8-12 .. 8-14: a rigid block (bonded discs, c = 1: never breaks) of width 20
    # and aspect ratio R = length / width 1 .. 20, long axis along the shear, centred in the
    # 600 x 250 matrix; simple shear 4e-5 to gamma 0.7 (results/tables/jeffery_8.csv at
    # gamma 0.1 .. 0.7). quick: 100 x 40, block width 4 (R = 20: 80 long), density 1 for the
    # matrix, the block's discs x16 (dt 0.04), 25x faster, to gamma 0.55.
    extends: ch8_verify_simple
    base:
      geometry: {setup: block, block_width: 20.0}
    presets:
      smoke:
        packing: {width: 24.0, height: 12.0}
        geometry: {block_width: 3.0}
        material: {layer_density: 16.0}
      quick:
        packing: {width: 100.0, height: 40.0}
        geometry: {block_width: 4.0}
        material: {layer_density: 16.0}
        loading: {final_shear_strain: 0.55}
    preset_variants:
      smoke: [R1, R3]
    grids:
      - name: "R{R}"
        axes:
          R: {key: geometry.aspect_ratio, values: [1.0, 2.0, 3.0, 5.0, 10.0, 20.0]}
        preset_values: {smoke: {R: [1.0, 3.0]}}

  ch8_layer:
    # 8.5.1/8.5.2, Figs 8-15 .. 8-19, 8-25, 8-26: the oblique layer (open ends, through the
    # centre, dipping to the left: dextral shear against the dip) in simple shear at wall
    # velocity 0.01 for 18 000 time units (450 000 thesis steps); heights per dip from Table
    # 8-1 (the vertical distance between the layer's ends and the walls the same for every
    # dip). Cohesion 0.005 at every dip x 3 seeds; 0.003 and 0.01 at every dip (seed 1) and at
    # dip 15 x 3 seeds (the cohesion series of Fig 8-19). Fig 8-15 = d10.c0.005.s1.
    family: boudinage_shear
    # the layer's and the matrix's material (bond model, E, nu, tan phi, matrix viscosity,
    # rotational damping ...) are chapter 7's (config/ch7.yaml ch7_structure base), not a copy:
    # only the cohesion (the chapter's series) and the quick/smoke scaling keys are ch. 8's
    material_from: ch7_structure
    base:
      seed: 1
      packing: {width: 600.0, height: 290.0, r_min: 0.2, r_max: 1.0}
      geometry: {setup: layer, dip: 10.0, thickness: 20.0, ends: open, dip_direction: left}
      material: {cohesion: 0.005}
      loading: {mode: simple, shear_velocity: 0.01, t0: 5000, t1: 10000, wall_mass: 10.0,
                duration: 18000.0}
      run: {steps: 1, dt_factor: 0.05, newton_damping: 0.0, record_every: 2000,
            events_every: 2000, snapshot_every: 36000, vtk_every: 0, checkpoint_every: 200000,
            keep_checkpoints: 1, progress_seconds: 60, max_steps: 3000000, max_wall_s: 345600}
      guards: {max_speed: 1.0}
    presets:
      smoke:
        # 20 wide, layer 2 thick, 180x faster for 100 time units, c x 180
        packing: {width: 20.0, height: 12.0}
        geometry: {thickness: 2.0}
        material: {layer_scale: 180.0, layer_density: 16.0}
        loading: {speedup: 180.0, t0: 50, t1: 100}
        run: {dt_factor: 0.2, record_every: 50, events_every: 50, snapshot_every: 250,
              checkpoint_every: 0, progress_seconds: 5}
      quick:
        packing: {width: 60.0}
        geometry: {thickness: 4.0}
        material: {layer_scale: 20.0, layer_density: 16.0}
        loading: {speedup: 20.0, t0: 500, t1: 1000}
        run: {dt_factor: 0.2, record_every: 250, events_every: 250, snapshot_every: 900,
              checkpoint_every: 0, progress_seconds: 30}
      paper: {}
    preset_variants:
      smoke: [d10.c0.005.s1]
    grids:
      - &dip_grid
        name: "d{dip}.c{c}.s{seed}"
        axes:
          seed: {key: seed, values: [1, 2, 3]}
          c: {key: material.cohesion, values: [0.005]}
          # dip, model height, and the thesis model's height the velocity refers to (Table 8-1)
          dip: {key: [geometry.dip, packing.height, loading.reference_height],
                values: [[2.0, 205.0, 205.0], [5.0, 235.0, 235.0], [10.0, 290.0, 290.0],
                         [15.0, 345.0, 345.0]]}
        preset_values:
          quick: {dip: [[2.0, 22.5, 205.0], [5.0, 25.7, 235.0], [10.0, 31.0, 290.0],
                        [15.0, 36.6, 345.0]]}
          smoke: {seed: [1], dip: [[10.0, 12.0, 290.0]]}
      - {<<: *dip_grid, axes: {seed: {key: seed, values: [1]},
                               c: {key: material.cohesion, values: [0.003, 0.01]},
                               dip: {key: [geometry.dip, packing.height,
                                           loading.reference_height],
                                     values: [[2.0, 205.0, 205.0], [5.0, 235.0, 235.0],
                                              [10.0, 290.0, 290.0], [15.0, 345.0, 345.0]]}}}
      - {<<: *dip_grid, axes: {seed: {key: seed, values: [2, 3]},
                               c: {key: material.cohesion, values: [0.003, 0.01]},
                               dip: {key: [geometry.dip, packing.height,
                                           loading.reference_height],
                                     values: [[15.0, 345.0, 345.0]]}},
         preset_values: {quick: {dip: [[15.0, 36.6, 345.0]]},
                         smoke: {seed: [2], dip: [[15.0, 14.0, 345.0]]}}}

  ch8_rate:
    # 8.5.1, Table 8-3, Figs 8-20 .. 8-24: dip 15, c = 0.005, wall velocity 0.005 / 0.02 / 0.03
    # (shear strain rates 1.17e-6 / 4.69e-6 / 7.03e-6 per thesis step; final 52 / 208 / 311 %)
    # x 3 seeds; 0.01 (2.34e-6, 104 %) is ch8_layer d15.c0.005.s*.
    extends: ch8_layer
    base:
      packing: {height: 345.0}
      geometry: {dip: 15.0}
      loading: {reference_height: 345.0}
    presets:
      smoke: {packing: {height: 14.0}}
      quick: {packing: {height: 36.6}}
    preset_variants:
      smoke: [v0.03.s1]
    grids:
      - name: "v{v}.s{seed}"
        axes:
          seed: {key: seed, values: [1, 2, 3]}
          v: {key: loading.shear_velocity, values: [0.005, 0.02, 0.03]}

  ch8_indip:
    # 8.5.3, Figs 8-27 .. 8-29: shear in the dip direction (the layer dips to the right):
    # dip 15, velocity 0.01 (104 %), c = 0.001 (folds) and 0.005 (stays competent), 3 seeds
    extends: ch8_rate
    base:
      geometry: {dip_direction: right}
    preset_variants:
      smoke: [c0.001.s1]
    grids:
      - name: "c{c}.s{seed}"
        axes:
          seed: {key: seed, values: [1, 2, 3]}
          c: {key: material.cohesion, values: [0.001, 0.005]}

  ch8_subsimple:
    # 8.5.4, Figs 8-30, 8-31: sub-simple shear ("Wk 0.3": pure-shear rate 2e-6, simple-shear
    # rate 5e-6 per thesis step = 5e-5, 1.25e-4 per time; final strain ~30 %, shear 70 %),
    # dip 10, against (left) and in (right) the dip direction, c = 0.002 / 0.005 / 0.01 / 0.02;
    # seeds 2, 3 for the against-dip c <= 0.01 (the structure-type claims)
    # confinement: 0.001 per unit length (ch8_verify_subsimple_pl: read as a total force the
    # walls do not contract), x the speedup at quick / smoke
    extends: ch8_layer
    base:
      loading: {mode: sub_simple, strain_rate: 5.0e-5, shear_rate: 1.25e-4,
                confining_force: 0.0, confining_stress: 0.001, final_shear_strain: 0.7}
    presets:
      smoke: {packing: {height: 12.0}, loading: {confining_stress: 0.02}}
      quick: {packing: {height: 31.0}, loading: {confining_stress: 0.02}}
    preset_variants:
      smoke: [left.c0.005.s1]
    grids:
      - name: "{side}.c{c}.s{seed}"
        axes:
          seed: {key: seed, values: [1]}
          side: {key: geometry.dip_direction, values: [left, right]}
          c: {key: material.cohesion, values: [0.002, 0.005, 0.01, 0.02]}
      - name: "{side}.c{c}.s{seed}"
        axes:
          seed: {key: seed, values: [2, 3]}
          side: {key: geometry.dip_direction, values: [left]}
          c: {key: material.cohesion, values: [0.002, 0.005, 0.01]}

  ch8_pure_stage:
    # 8.5.5, Figs 8-32 .. 8-35, stage 1 of the two-stage run and the pure-shear one-stage
    # counterpart: dip 10 (against), c = 0.01, pure shear (side walls apart, top/bottom pushed
    # with f = 0.01 x current length, ch. 7) at 3e-5 per time (1.2e-6 per thesis step) to an
    # extension of 0.47 (the one-stage sub-simple run's normal strain). Rates of 8.5.5 are not
    # all in the text: the one-stage sub-simple pair is chosen so that it reaches eps 0.47 and
    # gamma 0.62 together (Fig 8-33).
    extends: ch8_layer
    base:
      material: {cohesion: 0.01}
      loading: {mode: pure, strain_rate: 3.0e-5, confining_stress: 0.01, final_strain: 0.47}
      # its final state (O.save) is what ch8_two_stage continues
      run: {save_state: true}
    presets:
      smoke: {packing: {height: 12.0}}
      quick: {packing: {height: 31.0}}
    preset_variants:
      smoke: [s1]
    grids:
      - name: "s{seed}"
        axes: {seed: {key: seed, values: [1, 2, 3]}}

  ch8_two_stage:
    # 8.5.5, Fig 8-32: stage 2, simple shear at 3.2e-6 per thesis step (8e-5 per time) to
    # gamma 1.42, continuing stage 1's run (continue_from: the runner loads its final state,
    # snapshots/final_state.yade.gz, a declared input: workflow/rules/ch8.smk); the shear ramps
    # in over t0..t1 of this stage
    extends: ch8_pure_stage
    base:
      loading: {mode: simple, shear_rate: 8.0e-5, final_shear_strain: 1.42}
      run: {save_state: false}
    preset_variants:
      smoke: [s1]
    grids:
      - name: "s{seed}"
        axes:
          seed: {key: [seed, continue_from],
                 values: [[1, {scene: ch8_pure_stage, variant: s1}],
                          [2, {scene: ch8_pure_stage, variant: s2}],
                          [3, {scene: ch8_pure_stage, variant: s3}]]}

  ch8_one_stage:
    # 8.5.5, Fig 8-33: the one-stage counterpart, sub-simple shear from the start: extension
    # 3e-5 and shear 4e-5 per time (1.2e-6, 1.6e-6 per thesis step) to gamma 0.62 (eps 0.47)
    extends: ch8_pure_stage
    base:
      loading: {mode: sub_simple, strain_rate: 3.0e-5, shear_rate: 4.0e-5,
                confining_force: 0.0, confining_stress: 0.001, final_shear_strain: 0.62}
      run: {save_state: false}
    presets:
      smoke: {loading: {confining_stress: 0.02}}
      quick: {loading: {confining_stress: 0.02}}
    preset_variants:
      smoke: [s1]
    grids:
      - name: "s{seed}"
        axes: {seed: {key: seed, values: [1, 2, 3]}}

  ch8_simple_stage:
    # 8.5.5, Fig 8-34: simple shear alone (4e-5 per time) to gamma 0.62, same layer
    extends: ch8_pure_stage
    base:
      loading: {mode: simple, shear_rate: 4.0e-5, final_shear_strain: 0.62}
      run: {save_state: false}
    preset_variants:
      smoke: [s1]
    grids:
      - name: "s{seed}"
        axes: {seed: {key: seed, values: [1, 2, 3]}}
