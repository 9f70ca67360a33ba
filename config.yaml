# Reproduction of Komoroczi (2014). `preset` picks the fidelity of every scene:
#   smoke  - CI: seconds per scene;  quick - default: the whole reproduction on 2 cores in hours;
#   paper  - the thesis's own sizes.
# Override from the command line: snakemake --cores 2 --config preset=smoke
# A scene = a family (how it is built, yade_scripts/scenes.py) + parameters (`base`), changed per
# preset (`presets`) and per variant (`variants`); the resolved spec of each run is written to
# results/runs/<scene>/<variant>/spec.json. Validated by workflow/schemas/config.schema.yaml.
preset: quick
threads_per_run: 1

scenes:
  # Issue 2's end-to-end chain: a bonded rectangular sample compressed between two walls.
  bonded_compression:
    family: bonded_compression
    figure: fig_calib_compression
    base:
      seed: 1
      packing: {width: 20.0, height: 40.0, r_min: 0.2, r_max: 1.0}
      material: {young: 1.0, poisson: 0.3, density: 1.0, cohesion: 0.01, tan_phi: 0.6,
                 bond_detection_factor: 1.1}
      loading: {strain_rate: 2.0e-5, t0: 200, t1: 1000}
      run: {steps: 20000, dt_factor: 0.3, newton_damping: 0.2, record_every: 50,
            events_every: 50, snapshot_every: 5000, vtk_every: 10000, checkpoint_every: 5000,
            keep_checkpoints: 2, progress_seconds: 30, max_steps: 2000000, max_wall_s: 86400}
      guards: {max_speed: 1.0}
    presets:
      smoke:
        packing: {width: 10.0, height: 20.0}
        loading: {strain_rate: 1.0e-4, t0: 100, t1: 500}
        run: {steps: 3000, snapshot_every: 1000, vtk_every: 1500, checkpoint_every: 1000,
              record_every: 20, events_every: 20, progress_seconds: 5}
      quick: {}
      paper:
        packing: {width: 60.0, height: 120.0}
        run: {steps: 60000, snapshot_every: 10000, vtk_every: 20000, checkpoint_every: 10000}
    variants:
      c0.01: {}
      c0.02: {material: {cohesion: 0.02}}

  # Issue 4 calibration: quasi-viscous matrix (Abe & Urai 2012) under pure shear at four strain
  # rates x three packing seeds -> differential stress vs strain rate -> macroscopic viscosity
  # (thesis: alpha = 0.1 gives 4.03 +/- 0.31). Left/right walls pull apart, top/bottom walls hold
  # a confining stress (the thesis's ch. 7 loading). Variant names: r<rate>.s<seed>.
  viscous_calibration:
    family: viscous_pure_shear
    base: &viscous_base
      seed: 1
      packing: {width: 40.0, height: 40.0, r_min: 0.2, r_max: 1.0}
      material: &viscous_material {young: 1.0, density: 1.0, stiffness: 1.0, viscosity: 0.1,
                                   cutoff: 1.0}
      loading: {strain_rate: 1.0e-3, t0: 1000, t1: 2000, confining_stress: 0.02,
                wall_mass: 1.0, final_strain: 0.08}
      run: {steps: 1, dt_factor: 0.2, newton_damping: 0.0, record_every: 50,
            events_every: 1000, snapshot_every: 0, vtk_every: 0, checkpoint_every: 0,
            keep_checkpoints: 1, progress_seconds: 30, max_steps: 2000000, max_wall_s: 86400}
      guards: {max_speed: 1.0}
    presets: &viscous_presets
      smoke:
        packing: {width: 16.0, height: 16.0}
        loading: {final_strain: 0.02, t0: 500, t1: 1000}
        run: {progress_seconds: 5, record_every: 25}
      quick: {}
      paper:
        packing: {width: 80.0, height: 80.0}
        loading: {final_strain: 0.15}
    # smoke: the four rates x three seeds at one size; quick/paper also at ~0.7x and 0.5x of the
    # preset's width (issue 4 item 5, results/calibration/viscous_resolution.csv);
    # materials.csv uses the preset's own size (the r<rate>.s<seed> variants)
    preset_variants:
      smoke:
        [r1.0e-4.s1, r2.0e-4.s1, r4.0e-4.s1, r8.0e-4.s1, r1.0e-4.s2, r2.0e-4.s2,
         r4.0e-4.s2, r8.0e-4.s2, r1.0e-4.s3, r2.0e-4.s3, r4.0e-4.s3, r8.0e-4.s3]
      quick:
        [r1.0e-4.s1, r2.0e-4.s1, r4.0e-4.s1, r8.0e-4.s1, r1.0e-4.s2, r2.0e-4.s2,
         r4.0e-4.s2, r8.0e-4.s2, r1.0e-4.s3, r2.0e-4.s3, r4.0e-4.s3, r8.0e-4.s3,
         w28.r1.0e-4.s1, w28.r2.0e-4.s1, w28.r4.0e-4.s1, w28.r8.0e-4.s1, w28.r1.0e-4.s2,
         w28.r2.0e-4.s2, w28.r4.0e-4.s2, w28.r8.0e-4.s2, w28.r1.0e-4.s3, w28.r2.0e-4.s3,
         w28.r4.0e-4.s3, w28.r8.0e-4.s3, w20.r1.0e-4.s1, w20.r2.0e-4.s1, w20.r4.0e-4.s1,
         w20.r8.0e-4.s1, w20.r1.0e-4.s2, w20.r2.0e-4.s2, w20.r4.0e-4.s2, w20.r8.0e-4.s2,
         w20.r1.0e-4.s3, w20.r2.0e-4.s3, w20.r4.0e-4.s3, w20.r8.0e-4.s3]
      paper:
        [r1.0e-4.s1, r2.0e-4.s1, r4.0e-4.s1, r8.0e-4.s1, r1.0e-4.s2, r2.0e-4.s2,
         r4.0e-4.s2, r8.0e-4.s2, r1.0e-4.s3, r2.0e-4.s3, r4.0e-4.s3, r8.0e-4.s3,
         w56.r1.0e-4.s1, w56.r2.0e-4.s1, w56.r4.0e-4.s1, w56.r8.0e-4.s1, w56.r1.0e-4.s2,
         w56.r2.0e-4.s2, w56.r4.0e-4.s2, w56.r8.0e-4.s2, w56.r1.0e-4.s3, w56.r2.0e-4.s3,
         w56.r4.0e-4.s3, w56.r8.0e-4.s3, w40.r1.0e-4.s1, w40.r2.0e-4.s1, w40.r4.0e-4.s1,
         w40.r8.0e-4.s1, w40.r1.0e-4.s2, w40.r2.0e-4.s2, w40.r4.0e-4.s2, w40.r8.0e-4.s2,
         w40.r1.0e-4.s3, w40.r2.0e-4.s3, w40.r4.0e-4.s3, w40.r8.0e-4.s3]
    variants:
      r1.0e-4.s1: {seed: 1, loading: {strain_rate: 1.0e-4}}
      r2.0e-4.s1: {seed: 1, loading: {strain_rate: 2.0e-4}}
      r4.0e-4.s1: {seed: 1, loading: {strain_rate: 4.0e-4}}
      r8.0e-4.s1: {seed: 1, loading: {strain_rate: 8.0e-4}}
      r1.0e-4.s2: {seed: 2, loading: {strain_rate: 1.0e-4}}
      r2.0e-4.s2: {seed: 2, loading: {strain_rate: 2.0e-4}}
      r4.0e-4.s2: {seed: 2, loading: {strain_rate: 4.0e-4}}
      r8.0e-4.s2: {seed: 2, loading: {strain_rate: 8.0e-4}}
      r1.0e-4.s3: {seed: 3, loading: {strain_rate: 1.0e-4}}
      r2.0e-4.s3: {seed: 3, loading: {strain_rate: 2.0e-4}}
      r4.0e-4.s3: {seed: 3, loading: {strain_rate: 4.0e-4}}
      r8.0e-4.s3: {seed: 3, loading: {strain_rate: 8.0e-4}}
      # resolution x seed study: square samples of width W (~W/1.2 discs across)
      w20.r1.0e-4.s1: {seed: 1, packing: {width: 20.0, height: 20.0}, loading: {strain_rate: 1.0e-4}}
      w20.r2.0e-4.s1: {seed: 1, packing: {width: 20.0, height: 20.0}, loading: {strain_rate: 2.0e-4}}
      w20.r4.0e-4.s1: {seed: 1, packing: {width: 20.0, height: 20.0}, loading: {strain_rate: 4.0e-4}}
      w20.r8.0e-4.s1: {seed: 1, packing: {width: 20.0, height: 20.0}, loading: {strain_rate: 8.0e-4}}
      w20.r1.0e-4.s2: {seed: 2, packing: {width: 20.0, height: 20.0}, loading: {strain_rate: 1.0e-4}}
      w20.r2.0e-4.s2: {seed: 2, packing: {width: 20.0, height: 20.0}, loading: {strain_rate: 2.0e-4}}
      w20.r4.0e-4.s2: {seed: 2, packing: {width: 20.0, height: 20.0}, loading: {strain_rate: 4.0e-4}}
      w20.r8.0e-4.s2: {seed: 2, packing: {width: 20.0, height: 20.0}, loading: {strain_rate: 8.0e-4}}
      w20.r1.0e-4.s3: {seed: 3, packing: {width: 20.0, height: 20.0}, loading: {strain_rate: 1.0e-4}}
      w20.r2.0e-4.s3: {seed: 3, packing: {width: 20.0, height: 20.0}, loading: {strain_rate: 2.0e-4}}
      w20.r4.0e-4.s3: {seed: 3, packing: {width: 20.0, height: 20.0}, loading: {strain_rate: 4.0e-4}}
      w20.r8.0e-4.s3: {seed: 3, packing: {width: 20.0, height: 20.0}, loading: {strain_rate: 8.0e-4}}
      w28.r1.0e-4.s1: {seed: 1, packing: {width: 28.0, height: 28.0}, loading: {strain_rate: 1.0e-4}}
      w28.r2.0e-4.s1: {seed: 1, packing: {width: 28.0, height: 28.0}, loading: {strain_rate: 2.0e-4}}
      w28.r4.0e-4.s1: {seed: 1, packing: {width: 28.0, height: 28.0}, loading: {strain_rate: 4.0e-4}}
      w28.r8.0e-4.s1: {seed: 1, packing: {width: 28.0, height: 28.0}, loading: {strain_rate: 8.0e-4}}
      w28.r1.0e-4.s2: {seed: 2, packing: {width: 28.0, height: 28.0}, loading: {strain_rate: 1.0e-4}}
      w28.r2.0e-4.s2: {seed: 2, packing: {width: 28.0, height: 28.0}, loading: {strain_rate: 2.0e-4}}
      w28.r4.0e-4.s2: {seed: 2, packing: {width: 28.0, height: 28.0}, loading: {strain_rate: 4.0e-4}}
      w28.r8.0e-4.s2: {seed: 2, packing: {width: 28.0, height: 28.0}, loading: {strain_rate: 8.0e-4}}
      w28.r1.0e-4.s3: {seed: 3, packing: {width: 28.0, height: 28.0}, loading: {strain_rate: 1.0e-4}}
      w28.r2.0e-4.s3: {seed: 3, packing: {width: 28.0, height: 28.0}, loading: {strain_rate: 2.0e-4}}
      w28.r4.0e-4.s3: {seed: 3, packing: {width: 28.0, height: 28.0}, loading: {strain_rate: 4.0e-4}}
      w28.r8.0e-4.s3: {seed: 3, packing: {width: 28.0, height: 28.0}, loading: {strain_rate: 8.0e-4}}
      w40.r1.0e-4.s1: {seed: 1, packing: {width: 40.0, height: 40.0}, loading: {strain_rate: 1.0e-4}}
      w40.r2.0e-4.s1: {seed: 1, packing: {width: 40.0, height: 40.0}, loading: {strain_rate: 2.0e-4}}
      w40.r4.0e-4.s1: {seed: 1, packing: {width: 40.0, height: 40.0}, loading: {strain_rate: 4.0e-4}}
      w40.r8.0e-4.s1: {seed: 1, packing: {width: 40.0, height: 40.0}, loading: {strain_rate: 8.0e-4}}
      w40.r1.0e-4.s2: {seed: 2, packing: {width: 40.0, height: 40.0}, loading: {strain_rate: 1.0e-4}}
      w40.r2.0e-4.s2: {seed: 2, packing: {width: 40.0, height: 40.0}, loading: {strain_rate: 2.0e-4}}
      w40.r4.0e-4.s2: {seed: 2, packing: {width: 40.0, height: 40.0}, loading: {strain_rate: 4.0e-4}}
      w40.r8.0e-4.s2: {seed: 2, packing: {width: 40.0, height: 40.0}, loading: {strain_rate: 8.0e-4}}
      w40.r1.0e-4.s3: {seed: 3, packing: {width: 40.0, height: 40.0}, loading: {strain_rate: 1.0e-4}}
      w40.r2.0e-4.s3: {seed: 3, packing: {width: 40.0, height: 40.0}, loading: {strain_rate: 2.0e-4}}
      w40.r4.0e-4.s3: {seed: 3, packing: {width: 40.0, height: 40.0}, loading: {strain_rate: 4.0e-4}}
      w40.r8.0e-4.s3: {seed: 3, packing: {width: 40.0, height: 40.0}, loading: {strain_rate: 8.0e-4}}
      w56.r1.0e-4.s1: {seed: 1, packing: {width: 56.0, height: 56.0}, loading: {strain_rate: 1.0e-4}}
      w56.r2.0e-4.s1: {seed: 1, packing: {width: 56.0, height: 56.0}, loading: {strain_rate: 2.0e-4}}
      w56.r4.0e-4.s1: {seed: 1, packing: {width: 56.0, height: 56.0}, loading: {strain_rate: 4.0e-4}}
      w56.r8.0e-4.s1: {seed: 1, packing: {width: 56.0, height: 56.0}, loading: {strain_rate: 8.0e-4}}
      w56.r1.0e-4.s2: {seed: 2, packing: {width: 56.0, height: 56.0}, loading: {strain_rate: 1.0e-4}}
      w56.r2.0e-4.s2: {seed: 2, packing: {width: 56.0, height: 56.0}, loading: {strain_rate: 2.0e-4}}
      w56.r4.0e-4.s2: {seed: 2, packing: {width: 56.0, height: 56.0}, loading: {strain_rate: 4.0e-4}}
      w56.r8.0e-4.s2: {seed: 2, packing: {width: 56.0, height: 56.0}, loading: {strain_rate: 8.0e-4}}
      w56.r1.0e-4.s3: {seed: 3, packing: {width: 56.0, height: 56.0}, loading: {strain_rate: 1.0e-4}}
      w56.r2.0e-4.s3: {seed: 3, packing: {width: 56.0, height: 56.0}, loading: {strain_rate: 2.0e-4}}
      w56.r4.0e-4.s3: {seed: 3, packing: {width: 56.0, height: 56.0}, loading: {strain_rate: 4.0e-4}}
      w56.r8.0e-4.s3: {seed: 3, packing: {width: 56.0, height: 56.0}, loading: {strain_rate: 8.0e-4}}

  # Experiment (issue 4, docs/calibration.md): dashpot length (r1 + r2) / 2 as the thesis's text
  # writes (D_ij = (R_i + R_j)/2), against r1 + r2 of ESyS's LinearDashpot source (our default).
  # Same packings, rates and seeds as viscous_calibration at the preset's size; its own target
  # results/calibration/viscous_dashpot_experiment.csv, not part of 'all'.
  viscous_dashpot_half:
    family: viscous_pure_shear
    base:
      <<: *viscous_base
      material: {<<: *viscous_material, dash_half: true}
    presets: *viscous_presets
    variants:
      r1.0e-4.s1: {seed: 1, loading: {strain_rate: 1.0e-4}}
      r2.0e-4.s1: {seed: 1, loading: {strain_rate: 2.0e-4}}
      r4.0e-4.s1: {seed: 1, loading: {strain_rate: 4.0e-4}}
      r8.0e-4.s1: {seed: 1, loading: {strain_rate: 8.0e-4}}
      r1.0e-4.s2: {seed: 2, loading: {strain_rate: 1.0e-4}}
      r2.0e-4.s2: {seed: 2, loading: {strain_rate: 2.0e-4}}
      r4.0e-4.s2: {seed: 2, loading: {strain_rate: 4.0e-4}}
      r8.0e-4.s2: {seed: 2, loading: {strain_rate: 8.0e-4}}
      r1.0e-4.s3: {seed: 3, loading: {strain_rate: 1.0e-4}}
      r2.0e-4.s3: {seed: 3, loading: {strain_rate: 2.0e-4}}
      r4.0e-4.s3: {seed: 3, loading: {strain_rate: 4.0e-4}}
      r8.0e-4.s3: {seed: 3, loading: {strain_rate: 8.0e-4}}

  # Experiment (docs/calibration.md): micro-viscosity x4 (alpha = 0.4), same packings, rates and
  # seeds: does the macroscopic slope scale with the dashpot? Part of the dashpot target.
  viscous_alpha_x4:
    family: viscous_pure_shear
    base:
      <<: *viscous_base
      material: {<<: *viscous_material, viscosity: 0.4}
    presets: *viscous_presets
    variants:
      r1.0e-4.s1: {seed: 1, loading: {strain_rate: 1.0e-4}}
      r2.0e-4.s1: {seed: 1, loading: {strain_rate: 2.0e-4}}
      r4.0e-4.s1: {seed: 1, loading: {strain_rate: 4.0e-4}}
      r8.0e-4.s1: {seed: 1, loading: {strain_rate: 8.0e-4}}
      r1.0e-4.s2: {seed: 2, loading: {strain_rate: 1.0e-4}}
      r2.0e-4.s2: {seed: 2, loading: {strain_rate: 2.0e-4}}
      r4.0e-4.s2: {seed: 2, loading: {strain_rate: 4.0e-4}}
      r8.0e-4.s2: {seed: 2, loading: {strain_rate: 8.0e-4}}
      r1.0e-4.s3: {seed: 3, loading: {strain_rate: 1.0e-4}}
      r2.0e-4.s3: {seed: 3, loading: {strain_rate: 2.0e-4}}
      r4.0e-4.s3: {seed: 3, loading: {strain_rate: 4.0e-4}}
      r8.0e-4.s3: {seed: 3, loading: {strain_rate: 8.0e-4}}

  # Experiment (docs/calibration.md): disc density / 4 (inertial number / 2 at the same rate),
  # same packings, rates and seeds: is the rate dependence inertial? Part of the dashpot target.
  viscous_density_quarter:
    family: viscous_pure_shear
    base:
      <<: *viscous_base
      material: {<<: *viscous_material, density: 0.25}
    presets: *viscous_presets
    variants:
      r1.0e-4.s1: {seed: 1, loading: {strain_rate: 1.0e-4}}
      r2.0e-4.s1: {seed: 1, loading: {strain_rate: 2.0e-4}}
      r4.0e-4.s1: {seed: 1, loading: {strain_rate: 4.0e-4}}
      r8.0e-4.s1: {seed: 1, loading: {strain_rate: 8.0e-4}}
      r1.0e-4.s2: {seed: 2, loading: {strain_rate: 1.0e-4}}
      r2.0e-4.s2: {seed: 2, loading: {strain_rate: 2.0e-4}}
      r4.0e-4.s2: {seed: 2, loading: {strain_rate: 4.0e-4}}
      r8.0e-4.s2: {seed: 2, loading: {strain_rate: 8.0e-4}}
      r1.0e-4.s3: {seed: 3, loading: {strain_rate: 1.0e-4}}
      r2.0e-4.s3: {seed: 3, loading: {strain_rate: 2.0e-4}}
      r4.0e-4.s3: {seed: 3, loading: {strain_rate: 4.0e-4}}
      r8.0e-4.s3: {seed: 3, loading: {strain_rate: 8.0e-4}}

  # Issue 4 calibration: bonded BrittleBeam-analogue material. Uniaxial tension (rows bonded to
  # the walls) -> tensile strength, Young's modulus; biaxial compression at several confining
  # stresses -> peak sigma_1 vs sigma_3 -> Mohr-Coulomb cohesion and friction angle (thesis:
  # phi = 24 +/- 0.8 deg, macro cohesion = 0.28 x micro cohesion, tensile strength ~ cohesion).
  bonded_calibration_tension:
    family: bonded_tension
    base: &bonded_base
      seed: 1
      packing: {width: 20.0, height: 40.0, r_min: 0.2, r_max: 1.0}
      material: &bonded_material {young: 1.0, poisson: 0.3, density: 1.0, cohesion: 0.01,
                                  tan_phi: 0.6, bond_detection_factor: 1.05,
                                  bond_model: brittle_beam, rot_damping: 0.01}
      loading: {strain_rate: 1.0e-4, t0: 0, t1: 1000, confining_stress: 0.0, wall_mass: 10.0}
      run: {steps: 20000, dt_factor: 0.5, newton_damping: 0.2, record_every: 50,
            events_every: 50, snapshot_every: 0, vtk_every: 0, checkpoint_every: 0,
            keep_checkpoints: 1, progress_seconds: 30, max_steps: 2000000, max_wall_s: 86400}
      guards: {max_speed: 1.0}
    presets: &tension_presets
      smoke:
        packing: {width: 10.0, height: 20.0}
        run: {record_every: 25, events_every: 25, progress_seconds: 5}
      quick: {}
      paper:
        packing: {width: 40.0, height: 80.0}
        loading: {strain_rate: 5.0e-5}
        run: {steps: 40000}
    preset_variants:
      smoke: [c0.01]
      quick:
        [c0.01, w20_seed2, w20_seed3, w14_seed1, w14_seed2, w14_seed3, w10_seed1, w10_seed2,
         w10_seed3]
      paper:
        [c0.01, w40_seed2, w40_seed3, w28_seed1, w28_seed2, w28_seed3, w20_seed1, w20_seed2,
         w20_seed3]
    variants:
      c0.01: {}
      w10_seed1: {seed: 1, packing: {width: 10.0, height: 20.0}}
      w10_seed2: {seed: 2, packing: {width: 10.0, height: 20.0}}
      w10_seed3: {seed: 3, packing: {width: 10.0, height: 20.0}}
      w14_seed1: {seed: 1, packing: {width: 14.0, height: 28.0}}
      w14_seed2: {seed: 2, packing: {width: 14.0, height: 28.0}}
      w14_seed3: {seed: 3, packing: {width: 14.0, height: 28.0}}
      w20_seed1: {seed: 1, packing: {width: 20.0, height: 40.0}}
      w20_seed2: {seed: 2, packing: {width: 20.0, height: 40.0}}
      w20_seed3: {seed: 3, packing: {width: 20.0, height: 40.0}}
      w28_seed1: {seed: 1, packing: {width: 28.0, height: 56.0}}
      w28_seed2: {seed: 2, packing: {width: 28.0, height: 56.0}}
      w28_seed3: {seed: 3, packing: {width: 28.0, height: 56.0}}
      w40_seed2: {seed: 2, packing: {width: 40.0, height: 80.0}}
      w40_seed3: {seed: 3, packing: {width: 40.0, height: 80.0}}
  bonded_calibration_biaxial:
    family: bonded_biaxial
    base: &biaxial_base
      <<: *bonded_base
      # confined samples need ~10 % strain to reach their peak: 2e-4 (smooth curves at this rate)
      loading: {strain_rate: 2.0e-4, t0: 1000, t1: 2000, confining_stress: 0.0, wall_mass: 10.0}
      run: {steps: 80000, dt_factor: 0.5, newton_damping: 0.2, record_every: 50,
            events_every: 50, snapshot_every: 0, vtk_every: 0, checkpoint_every: 0,
            keep_checkpoints: 1, progress_seconds: 30, max_steps: 2000000, max_wall_s: 86400}
    presets: &biaxial_presets
      smoke:
        packing: {width: 10.0, height: 20.0}
        run: {steps: 60000, record_every: 25, events_every: 25, progress_seconds: 5}
      quick:
        run: {steps: 80000}
      paper:
        packing: {width: 40.0, height: 80.0}
        loading: {strain_rate: 1.0e-4}
        run: {steps: 160000}
    # smoke: the four confinements at one size and seed; quick/paper: three confinements x three
    # seeds x three resolutions (the preset's size, ~0.7x and 0.5x of it); materials.csv uses the
    # preset's own size (all seeds), results/calibration/bonded_resolution.csv all of them
    preset_variants:
      smoke: [s0, s0.005, s0.01, s0.02]
      quick:
        [s0, s0.01, s0.02, w20_seed2_s0, w20_seed2_s0.01, w20_seed2_s0.02, w20_seed3_s0,
         w20_seed3_s0.01, w20_seed3_s0.02, w14_seed1_s0, w14_seed1_s0.01, w14_seed1_s0.02,
         w14_seed2_s0, w14_seed2_s0.01, w14_seed2_s0.02, w14_seed3_s0, w14_seed3_s0.01,
         w14_seed3_s0.02, w10_seed1_s0, w10_seed1_s0.01, w10_seed1_s0.02, w10_seed2_s0,
         w10_seed2_s0.01, w10_seed2_s0.02, w10_seed3_s0, w10_seed3_s0.01, w10_seed3_s0.02]
      paper:
        [s0, s0.01, s0.02, w40_seed2_s0, w40_seed2_s0.01, w40_seed2_s0.02, w40_seed3_s0,
         w40_seed3_s0.01, w40_seed3_s0.02, w28_seed1_s0, w28_seed1_s0.01, w28_seed1_s0.02,
         w28_seed2_s0, w28_seed2_s0.01, w28_seed2_s0.02, w28_seed3_s0, w28_seed3_s0.01,
         w28_seed3_s0.02, w20_seed1_s0, w20_seed1_s0.01, w20_seed1_s0.02, w20_seed2_s0,
         w20_seed2_s0.01, w20_seed2_s0.02, w20_seed3_s0, w20_seed3_s0.01, w20_seed3_s0.02]
    variants:
      s0: {loading: {confining_stress: 0.0}}
      s0.005: {loading: {confining_stress: 0.005}}
      s0.01: {loading: {confining_stress: 0.01}}
      s0.02: {loading: {confining_stress: 0.02}}
      # resolution x seed study (issue 4 item 5): width W (~W/1.2 discs across), height 2W
      w10_seed1_s0: {seed: 1, packing: {width: 10.0, height: 20.0}, loading: {confining_stress: 0.0}}
      w10_seed1_s0.01: {seed: 1, packing: {width: 10.0, height: 20.0}, loading: {confining_stress: 0.01}}
      w10_seed1_s0.02: {seed: 1, packing: {width: 10.0, height: 20.0}, loading: {confining_stress: 0.02}}
      w10_seed2_s0: {seed: 2, packing: {width: 10.0, height: 20.0}, loading: {confining_stress: 0.0}}
      w10_seed2_s0.01: {seed: 2, packing: {width: 10.0, height: 20.0}, loading: {confining_stress: 0.01}}
      w10_seed2_s0.02: {seed: 2, packing: {width: 10.0, height: 20.0}, loading: {confining_stress: 0.02}}
      w10_seed3_s0: {seed: 3, packing: {width: 10.0, height: 20.0}, loading: {confining_stress: 0.0}}
      w10_seed3_s0.01: {seed: 3, packing: {width: 10.0, height: 20.0}, loading: {confining_stress: 0.01}}
      w10_seed3_s0.02: {seed: 3, packing: {width: 10.0, height: 20.0}, loading: {confining_stress: 0.02}}
      w14_seed1_s0: {seed: 1, packing: {width: 14.0, height: 28.0}, loading: {confining_stress: 0.0}}
      w14_seed1_s0.01: {seed: 1, packing: {width: 14.0, height: 28.0}, loading: {confining_stress: 0.01}}
      w14_seed1_s0.02: {seed: 1, packing: {width: 14.0, height: 28.0}, loading: {confining_stress: 0.02}}
      w14_seed2_s0: {seed: 2, packing: {width: 14.0, height: 28.0}, loading: {confining_stress: 0.0}}
      w14_seed2_s0.01: {seed: 2, packing: {width: 14.0, height: 28.0}, loading: {confining_stress: 0.01}}
      w14_seed2_s0.02: {seed: 2, packing: {width: 14.0, height: 28.0}, loading: {confining_stress: 0.02}}
      w14_seed3_s0: {seed: 3, packing: {width: 14.0, height: 28.0}, loading: {confining_stress: 0.0}}
      w14_seed3_s0.01: {seed: 3, packing: {width: 14.0, height: 28.0}, loading: {confining_stress: 0.01}}
      w14_seed3_s0.02: {seed: 3, packing: {width: 14.0, height: 28.0}, loading: {confining_stress: 0.02}}
      w20_seed1_s0: {seed: 1, packing: {width: 20.0, height: 40.0}, loading: {confining_stress: 0.0}}
      w20_seed1_s0.01: {seed: 1, packing: {width: 20.0, height: 40.0}, loading: {confining_stress: 0.01}}
      w20_seed1_s0.02: {seed: 1, packing: {width: 20.0, height: 40.0}, loading: {confining_stress: 0.02}}
      w20_seed2_s0: {seed: 2, packing: {width: 20.0, height: 40.0}, loading: {confining_stress: 0.0}}
      w20_seed2_s0.01: {seed: 2, packing: {width: 20.0, height: 40.0}, loading: {confining_stress: 0.01}}
      w20_seed2_s0.02: {seed: 2, packing: {width: 20.0, height: 40.0}, loading: {confining_stress: 0.02}}
      w20_seed3_s0: {seed: 3, packing: {width: 20.0, height: 40.0}, loading: {confining_stress: 0.0}}
      w20_seed3_s0.01: {seed: 3, packing: {width: 20.0, height: 40.0}, loading: {confining_stress: 0.01}}
      w20_seed3_s0.02: {seed: 3, packing: {width: 20.0, height: 40.0}, loading: {confining_stress: 0.02}}
      w28_seed1_s0: {seed: 1, packing: {width: 28.0, height: 56.0}, loading: {confining_stress: 0.0}}
      w28_seed1_s0.01: {seed: 1, packing: {width: 28.0, height: 56.0}, loading: {confining_stress: 0.01}}
      w28_seed1_s0.02: {seed: 1, packing: {width: 28.0, height: 56.0}, loading: {confining_stress: 0.02}}
      w28_seed2_s0: {seed: 2, packing: {width: 28.0, height: 56.0}, loading: {confining_stress: 0.0}}
      w28_seed2_s0.01: {seed: 2, packing: {width: 28.0, height: 56.0}, loading: {confining_stress: 0.01}}
      w28_seed2_s0.02: {seed: 2, packing: {width: 28.0, height: 56.0}, loading: {confining_stress: 0.02}}
      w28_seed3_s0: {seed: 3, packing: {width: 28.0, height: 56.0}, loading: {confining_stress: 0.0}}
      w28_seed3_s0.01: {seed: 3, packing: {width: 28.0, height: 56.0}, loading: {confining_stress: 0.01}}
      w28_seed3_s0.02: {seed: 3, packing: {width: 28.0, height: 56.0}, loading: {confining_stress: 0.02}}
      w40_seed2_s0: {seed: 2, packing: {width: 40.0, height: 80.0}, loading: {confining_stress: 0.0}}
      w40_seed2_s0.01: {seed: 2, packing: {width: 40.0, height: 80.0}, loading: {confining_stress: 0.01}}
      w40_seed2_s0.02: {seed: 2, packing: {width: 40.0, height: 80.0}, loading: {confining_stress: 0.02}}
      w40_seed3_s0: {seed: 3, packing: {width: 40.0, height: 80.0}, loading: {confining_stress: 0.0}}
      w40_seed3_s0.01: {seed: 3, packing: {width: 40.0, height: 80.0}, loading: {confining_stress: 0.01}}
      w40_seed3_s0.02: {seed: 3, packing: {width: 40.0, height: 80.0}, loading: {confining_stress: 0.02}}

  # Experiment (issue 4, docs/calibration.md): bending/twisting moments only on intact bonds
  # (YADE always_use_moment_law False: broken bonds and new contacts are Cundall-Strack friction
  # only, like ESyS's RotFriction), against all contacts (the default above). Same packings,
  # confinements and seeds as the calibration at the preset's size; its own target
  # results/calibration/bonded_rolling_experiment.csv, not part of 'all'.
  bonded_rolling_tension:
    family: bonded_tension
    base:
      <<: *bonded_base
      material: {<<: *bonded_material, rolling_resistance: bonds_only}
    presets: *tension_presets
    preset_variants:
      smoke: [seed1]
    variants:
      seed1: {seed: 1}
      seed2: {seed: 2}
      seed3: {seed: 3}
  bonded_rolling_biaxial:
    family: bonded_biaxial
    base:
      <<: *biaxial_base
      material: {<<: *bonded_material, rolling_resistance: bonds_only}
    presets: *biaxial_presets
    preset_variants:
      smoke: [seed1_s0, seed1_s0.01, seed1_s0.02]
    variants:
      seed1_s0: {seed: 1, loading: {confining_stress: 0.0}}
      seed1_s0.01: {seed: 1, loading: {confining_stress: 0.01}}
      seed1_s0.02: {seed: 1, loading: {confining_stress: 0.02}}
      seed2_s0: {seed: 2, loading: {confining_stress: 0.0}}
      seed2_s0.01: {seed: 2, loading: {confining_stress: 0.01}}
      seed2_s0.02: {seed: 2, loading: {confining_stress: 0.02}}
      seed3_s0: {seed: 3, loading: {confining_stress: 0.0}}
      seed3_s0.01: {seed: 3, loading: {confining_stress: 0.01}}
      seed3_s0.02: {seed: 3, loading: {confining_stress: 0.02}}

  # Experiment 2 (docs/calibration.md): bending/twisting moments of every contact, bonds
  # included, limited plastically to eta_roll min(r1, r2) |Fn| (YADE etaRoll = etaTwist = 0.1,
  # incremental moment form), against unlimited moments (the default). Its own target
  # results/calibration/bonded_etaroll_experiment.csv, not part of 'all'.
  bonded_etaroll_tension:
    family: bonded_tension
    base:
      <<: *bonded_base
      material: {<<: *bonded_material, eta_roll: 0.1}
    presets: *tension_presets
    preset_variants:
      smoke: [seed1]
    variants:
      seed1: {seed: 1}
      seed2: {seed: 2}
      seed3: {seed: 3}
  bonded_etaroll_biaxial:
    family: bonded_biaxial
    base:
      <<: *biaxial_base
      material: {<<: *bonded_material, eta_roll: 0.1}
    presets: *biaxial_presets
    preset_variants:
      smoke: [seed1_s0, seed1_s0.01, seed1_s0.02]
    variants:
      seed1_s0: {seed: 1, loading: {confining_stress: 0.0}}
      seed1_s0.01: {seed: 1, loading: {confining_stress: 0.01}}
      seed1_s0.02: {seed: 1, loading: {confining_stress: 0.02}}
      seed2_s0: {seed: 2, loading: {confining_stress: 0.0}}
      seed2_s0.01: {seed: 2, loading: {confining_stress: 0.01}}
      seed2_s0.02: {seed: 2, loading: {confining_stress: 0.02}}
      seed3_s0: {seed: 3, loading: {confining_stress: 0.0}}
      seed3_s0.01: {seed: 3, loading: {confining_stress: 0.01}}
      seed3_s0.02: {seed: 3, loading: {confining_stress: 0.02}}

  # Issue 5 / thesis 6.3 (Figs 6-4 .. 6-7): pure shear of a viscous SPH block driven by DEM
  # boundary layers (SPH-type coupling). Top/bottom walls displacement-controlled (ramp), side
  # walls force-controlled so that sigma_yy - sigma_xx = differential_stress. SI units. The
  # thesis gives no block size, spacing or density: block 0.1 m wide (our choice); density
  # scaling to a block Reynolds number (fluid.reynolds; thesis density 1000 is refused: see
  # ch6_extremes). Variant names: mu<viscosity>_s<differential stress>; mean stresses (initial
  # pressure) are permuted over the grid so that they are not confounded with sigma_diff.
  ch6_pure_shear:
    family: sph_pure_shear
    base: &ch6_base
      block: {width: 0.1, nx: 20, ny: 23, layers: 3, extension: 3, h_over_dx: 1.0}
      fluid: {viscosity: 1000.0, reynolds: 0.01, bulk_over_stress: 100.0,
              viscosity_model: full, dt_factor: 1.0, band_every: 10}
      loading: {differential_stress: 100.0, mean_stress: 600.0, rate_factor: 1.0,
                ramp_strain: 0.01, final_strain: 0.1, filter_steps: 50, wall_mass_factor: 1.0}
      run: {steps: 1, record_every: 50, events_every: 1000000, snapshot_every: 0, vtk_every: 0,
            checkpoint_every: 0, keep_checkpoints: 1, progress_seconds: 30, max_steps: 400000,
            max_wall_s: 3600}
      guards: {max_speed: 1.0}
    presets:
      smoke:
        block: {nx: 8, ny: 9}
        fluid: {reynolds: 0.04}
        loading: {final_strain: 0.06, filter_steps: 20}
        run: {record_every: 10, progress_seconds: 5}
      # quick: the multi-rate scheme, 4 fluid steps per YADE step (docs/results/ch6_3.md:
      # measured viscosity shift 2e-6 against k = 1, coupled step 1.16x the bare steps instead
      # of 1.57x); paper keeps k = 1, the thesis's one time step for both sides
      quick:
        fluid: {coupling_interval: 4}
      paper:
        block: {nx: 30, ny: 35}
    preset_variants:
      smoke: [mu1000_s60, mu1000_s100, mu1000_s140]
      quick: [mu500_s40, mu500_s100, mu500_s200, mu500_s300,
              mu1000_s40, mu1000_s100, mu1000_s200, mu1000_s300,
              mu2000_s40, mu2000_s100, mu2000_s200, mu2000_s300,
              mu3000_s40, mu3000_s100, mu3000_s200, mu3000_s300]
    variants:
      mu500_s40: {fluid: {viscosity: 500.0}, loading: {differential_stress: 40.0, mean_stress: 400.0}}
      mu500_s100: {fluid: {viscosity: 500.0}, loading: {differential_stress: 100.0, mean_stress: 800.0}}
      mu500_s150: {fluid: {viscosity: 500.0}, loading: {differential_stress: 150.0, mean_stress: 500.0}}
      mu500_s200: {fluid: {viscosity: 500.0}, loading: {differential_stress: 200.0, mean_stress: 1000.0}}
      mu500_s300: {fluid: {viscosity: 500.0}, loading: {differential_stress: 300.0, mean_stress: 600.0}}
      mu1000_s40: {fluid: {viscosity: 1000.0}, loading: {differential_stress: 40.0, mean_stress: 1000.0}}
      mu1000_s60: {fluid: {viscosity: 1000.0}, loading: {differential_stress: 60.0, mean_stress: 500.0}}
      mu1000_s80: {fluid: {viscosity: 1000.0}, loading: {differential_stress: 80.0, mean_stress: 700.0}}
      mu1000_s100: {fluid: {viscosity: 1000.0}, loading: {differential_stress: 100.0, mean_stress: 400.0}}
      mu1000_s120: {fluid: {viscosity: 1000.0}, loading: {differential_stress: 120.0, mean_stress: 900.0}}
      mu1000_s140: {fluid: {viscosity: 1000.0}, loading: {differential_stress: 140.0, mean_stress: 600.0}}
      mu1000_s200: {fluid: {viscosity: 1000.0}, loading: {differential_stress: 200.0, mean_stress: 600.0}}
      mu1000_s300: {fluid: {viscosity: 1000.0}, loading: {differential_stress: 300.0, mean_stress: 800.0}}
      mu1500_s40: {fluid: {viscosity: 1500.0}, loading: {differential_stress: 40.0, mean_stress: 600.0}}
      mu1500_s100: {fluid: {viscosity: 1500.0}, loading: {differential_stress: 100.0, mean_stress: 1000.0}}
      mu1500_s200: {fluid: {viscosity: 1500.0}, loading: {differential_stress: 200.0, mean_stress: 400.0}}
      mu1500_s300: {fluid: {viscosity: 1500.0}, loading: {differential_stress: 300.0, mean_stress: 800.0}}
      mu2000_s40: {fluid: {viscosity: 2000.0}, loading: {differential_stress: 40.0, mean_stress: 800.0}}
      mu2000_s100: {fluid: {viscosity: 2000.0}, loading: {differential_stress: 100.0, mean_stress: 600.0}}
      mu2000_s200: {fluid: {viscosity: 2000.0}, loading: {differential_stress: 200.0, mean_stress: 1000.0}}
      mu2000_s300: {fluid: {viscosity: 2000.0}, loading: {differential_stress: 300.0, mean_stress: 400.0}}
      mu3000_s40: {fluid: {viscosity: 3000.0}, loading: {differential_stress: 40.0, mean_stress: 600.0}}
      mu3000_s80: {fluid: {viscosity: 3000.0}, loading: {differential_stress: 80.0, mean_stress: 900.0}}
      mu3000_s100: {fluid: {viscosity: 3000.0}, loading: {differential_stress: 100.0, mean_stress: 400.0}}
      mu3000_s200: {fluid: {viscosity: 3000.0}, loading: {differential_stress: 200.0, mean_stress: 800.0}}
      mu3000_s300: {fluid: {viscosity: 3000.0}, loading: {differential_stress: 300.0, mean_stress: 1000.0}}

  # Issue 6 / thesis ch. 7: oblique boudinage under pure shear, "ductile matrix" setup (DEM only,
  # model units; yade_scripts/scenes_ch7.py). A brittle bonded layer (BrittleBeam-analogue,
  # micro cohesion `material.cohesion`, tan phi 0.6) dipping `geometry.dip` degrees down to the
  # right through the centre of a quasi-viscous matrix (alpha 0.1, k 1, rotational damping 0.01).
  # Side walls move apart (each at W eps_d: strain_rate = 2 eps_d = 4e-5 in the thesis, ramp
  # t0..t1); top/bottom walls push with confining_stress (the thesis's confining force f) x the
  # current side-wall distance. Steps from final_strain (thesis nt formula). dt = dt_factor x
  # r_min sqrt(density/young): 0.05 x 0.2 = 0.01 at density 1 (the thesis's ductile dt 0.04 is
  # above our critical estimate 0.014 of the BrittleBeam bond rotation of r = 0.2 discs).
  # Presets: paper = the thesis's sizes (~180k particles, 800 x 250, layer 20 thick; eps_final
  # is not in the text: 0.5 assumed). quick = 1/10 size (80 x 24, layer 4 thick, ~1.75k discs),
  # mass scaling x16 (density 16 -> dt 0.04, the thesis's dt) and 6.25x faster loading
  # (strain_rate 2.5e-4 instead of 4e-5), final strain 0.25: ~75 s per run on one core, the
  # whole chapter (30 runs) in ~20-30 min on 2 cores. Faster loading raises the matrix's viscous
  # stress 6.25x relative to the layer strength (changes the physics: see docs/results/ch7).
  # smoke = CI: 40 x 14, ~500 discs, 0.05 strain at 1e-3.
  ch7_structure:
    # Figs 7-5 .. 7-8: structure type vs cohesion c and confining force f (dip 10, open ends)
    family: boudinage_pure_shear
    base: &ch7_base
      seed: 1
      packing: {width: 800.0, height: 250.0, r_min: 0.2, r_max: 1.0}
      geometry: {dip: 10.0, thickness: 20.0, ends: open}
      material: {young: 1.0, poisson: 0.3, density: 1.0, cohesion: 0.1, tan_phi: 0.6,
                 bond_detection_factor: 1.05, bond_model: brittle_beam, stiffness: 1.0,
                 viscosity: 0.1, cutoff: 1.0, rot_damping: 0.01, layer_double: true}
      loading: {strain_rate: 4.0e-5, t0: 5000, t1: 10000, confining_stress: 0.01,
                wall_mass: 10.0, final_strain: 0.5}
      run: {steps: 1, dt_factor: 0.05, newton_damping: 0.0, record_every: 500,
            events_every: 500, snapshot_every: 25000, vtk_every: 0, checkpoint_every: 100000,
            keep_checkpoints: 1, progress_seconds: 60, max_steps: 3000000, max_wall_s: 172800}
      guards: {max_speed: 1.0}
    presets: &ch7_presets
      smoke:
        packing: {width: 40.0, height: 14.0}
        geometry: {thickness: 3.0}
        material: {density: 16.0}
        loading: {strain_rate: 1.0e-3, t0: 100, t1: 200, final_strain: 0.05}
        run: {record_every: 50, events_every: 50, snapshot_every: 350, checkpoint_every: 0,
              progress_seconds: 5}
      quick:
        packing: {width: 80.0, height: 24.0}
        geometry: {thickness: 4.0}
        material: {density: 16.0}
        loading: {strain_rate: 2.5e-4, t0: 500, t1: 1000, final_strain: 0.25}
        run: {record_every: 100, events_every: 100, snapshot_every: 1720, checkpoint_every: 0,
              progress_seconds: 30}
      paper: {}
    preset_variants:
      smoke: [c0.15_f0.01]
    variants:
      c0.1_f0.015: {material: {cohesion: 0.1}, loading: {confining_stress: 0.015}}
      c0.1_f0.01: {material: {cohesion: 0.1}, loading: {confining_stress: 0.01}}
      c0.15_f0.01: {material: {cohesion: 0.15}, loading: {confining_stress: 0.01}}

  ch7_cohesion:
    # Figs 7-10, 7-11, Table 7-4 (cohesion part): c = 0.002, 0.005, 0.075, 0.1 x 3 packing
    # seeds. The thesis's layer is 80 wide in a larger model (1500 x 430 read from Fig 7-9; the
    # confining force of the series is not in the text: 0.01 assumed). quick: layer 6 of 24.
    family: boudinage_pure_shear
    base:
      <<: *ch7_base
      packing: {width: 1500.0, height: 430.0, r_min: 0.2, r_max: 1.0}
      geometry: {dip: 10.0, thickness: 80.0, ends: open}
    presets:
      <<: *ch7_presets
      smoke:
        packing: {width: 40.0, height: 14.0}
        geometry: {thickness: 4.0}
        material: {density: 16.0}
        loading: {strain_rate: 1.0e-3, t0: 100, t1: 200, final_strain: 0.05}
        run: {record_every: 50, events_every: 50, snapshot_every: 350, checkpoint_every: 0,
              progress_seconds: 5}
      quick:
        packing: {width: 80.0, height: 24.0}
        geometry: {thickness: 6.0}
        material: {density: 16.0}
        loading: {strain_rate: 2.5e-4, t0: 500, t1: 1000, final_strain: 0.25}
        run: {record_every: 100, events_every: 100, snapshot_every: 1720, checkpoint_every: 0,
              progress_seconds: 30}
    preset_variants:
      smoke: [c0.002.s1]
    variants:
      c0.002.s1: {seed: 1, material: {cohesion: 0.002}}
      c0.005.s1: {seed: 1, material: {cohesion: 0.005}}
      c0.075.s1: {seed: 1, material: {cohesion: 0.075}}
      c0.1.s1: {seed: 1, material: {cohesion: 0.1}}
      c0.002.s2: {seed: 2, material: {cohesion: 0.002}}
      c0.005.s2: {seed: 2, material: {cohesion: 0.005}}
      c0.075.s2: {seed: 2, material: {cohesion: 0.075}}
      c0.1.s2: {seed: 2, material: {cohesion: 0.1}}
      c0.002.s3: {seed: 3, material: {cohesion: 0.002}}
      c0.005.s3: {seed: 3, material: {cohesion: 0.005}}
      c0.075.s3: {seed: 3, material: {cohesion: 0.075}}
      c0.1.s3: {seed: 3, material: {cohesion: 0.1}}

  ch7_rotation:
    # Figs 7-20, 7-21, Table 7-4 (dip part): block rotation for c = 0.01 (3 seeds) and 0.015
    # at dip 5, 10, 15 degrees, open ends.
    family: boudinage_pure_shear
    base:
      <<: *ch7_base
      material: {young: 1.0, poisson: 0.3, density: 1.0, cohesion: 0.01, tan_phi: 0.6,
                 bond_detection_factor: 1.05, bond_model: brittle_beam, stiffness: 1.0,
                 viscosity: 0.1, cutoff: 1.0, rot_damping: 0.01, layer_double: true}
    presets: *ch7_presets
    preset_variants:
      smoke: [c0.01_d10.s1]
    variants:
      c0.01_d5.s1: {seed: 1, geometry: {dip: 5.0}}
      c0.01_d10.s1: {seed: 1, geometry: {dip: 10.0}}
      c0.01_d15.s1: {seed: 1, geometry: {dip: 15.0}}
      c0.01_d5.s2: {seed: 2, geometry: {dip: 5.0}}
      c0.01_d10.s2: {seed: 2, geometry: {dip: 10.0}}
      c0.01_d15.s2: {seed: 2, geometry: {dip: 15.0}}
      c0.01_d5.s3: {seed: 3, geometry: {dip: 5.0}}
      c0.01_d10.s3: {seed: 3, geometry: {dip: 10.0}}
      c0.01_d15.s3: {seed: 3, geometry: {dip: 15.0}}
      c0.015_d5.s1: {seed: 1, geometry: {dip: 5.0}, material: {cohesion: 0.015}}
      c0.015_d10.s1: {seed: 1, geometry: {dip: 10.0}, material: {cohesion: 0.015}}
      c0.015_d15.s1: {seed: 1, geometry: {dip: 15.0}, material: {cohesion: 0.015}}

  ch7_ends:
    # Fig 7-22: layer ends (c = 0.01, dip 10); welded layers are 0.8 of the model width long
    family: boudinage_pure_shear
    base:
      <<: *ch7_base
      material: {young: 1.0, poisson: 0.3, density: 1.0, cohesion: 0.01, tan_phi: 0.6,
                 bond_detection_factor: 1.05, bond_model: brittle_beam, stiffness: 1.0,
                 viscosity: 0.1, cutoff: 1.0, rot_damping: 0.01, layer_double: true}
      geometry: {dip: 10.0, thickness: 20.0, ends: open, length: 640.0}
    presets:
      <<: *ch7_presets
      smoke:
        packing: {width: 40.0, height: 14.0}
        geometry: {thickness: 3.0, length: 32.0}
        material: {density: 16.0}
        loading: {strain_rate: 1.0e-3, t0: 100, t1: 200, final_strain: 0.05}
        run: {record_every: 50, events_every: 50, snapshot_every: 350, checkpoint_every: 0,
              progress_seconds: 5}
      quick:
        packing: {width: 80.0, height: 24.0}
        geometry: {thickness: 4.0, length: 64.0}
        material: {density: 16.0}
        loading: {strain_rate: 2.5e-4, t0: 500, t1: 1000, final_strain: 0.25}
        run: {record_every: 100, events_every: 100, snapshot_every: 1720, checkpoint_every: 0,
              progress_seconds: 30}
    preset_variants:
      smoke: [square_welded]
    variants:
      open: {geometry: {ends: open}}
      round_welded: {geometry: {ends: round_welded}}
      square_welded: {geometry: {ends: square_welded}}
      # seeds 2, 3 for the layer-end claim (C7-ends-square: one run per point needs 3 seeds)
      open.s2: {seed: 2, geometry: {ends: open}}
      round_welded.s2: {seed: 2, geometry: {ends: round_welded}}
      square_welded.s2: {seed: 2, geometry: {ends: square_welded}}
      open.s3: {seed: 3, geometry: {ends: open}}
      round_welded.s3: {seed: 3, geometry: {ends: round_welded}}
      square_welded.s3: {seed: 3, geometry: {ends: square_welded}}

  ch7_fidelity:
    # Issue 6 item 5 ("what quick loses"): the thesis's pinch-and-swell (c = 0.1, f = 0.015) and
    # torn (c = 0.15, f = 0.01) cases of ch7_structure, and c = 0.01 (torn at quick,
    # ch7_rotation c0.01_d10.s1), at the quick size, loaded 4x slower
    # (strain_rate 6.25e-5 instead of 2.5e-4, closer to the thesis's 4e-5; same mass scaling,
    # so 4x the steps). Compared with the ch7_structure quick runs in ch7_fidelity.csv; its own
    # target (ch7_fidelity), not part of the quick chapter budget (paper: one case, kept only
    # because the schema wants a non-empty list; paper is its own reference).
    family: boudinage_pure_shear
    base: *ch7_base
    presets:
      <<: *ch7_presets
      smoke:
        packing: {width: 40.0, height: 14.0}
        geometry: {thickness: 3.0}
        material: {density: 16.0}
        loading: {strain_rate: 2.5e-4, t0: 100, t1: 200, final_strain: 0.05}
        run: {record_every: 200, events_every: 200, snapshot_every: 1400, checkpoint_every: 0,
              progress_seconds: 5}
      quick:
        packing: {width: 80.0, height: 24.0}
        geometry: {thickness: 4.0}
        material: {density: 16.0}
        loading: {strain_rate: 6.25e-5, t0: 500, t1: 1000, final_strain: 0.25}
        run: {record_every: 400, events_every: 400, snapshot_every: 6880, checkpoint_every: 0,
              progress_seconds: 60}
    preset_variants:
      smoke: [c0.15_f0.01]
      paper: [c0.15_f0.01]
    variants:
      c0.1_f0.015: {material: {cohesion: 0.1}, loading: {confining_stress: 0.015}}
      c0.15_f0.01: {material: {cohesion: 0.15}, loading: {confining_stress: 0.01}}
      # a case that is torn at quick (= ch7_rotation c0.01_d10.s1, 4x slower)
      c0.01_f0.01: {material: {cohesion: 0.01}, loading: {confining_stress: 0.01}}

  ch7_elastic:
    # Figs 7-17, 7-19: elastic (bonded) matrix, thesis appendix "ELASTIC SETUP": every disc
    # bonded, matrix bonds (and matrix-layer bonds) E1 = 1, C1 = matrix_cohesion; layer bonds
    # E2 = 1 (no E contrast: the Fig 7-17 case), C2 = 0.05 or 0.15 (Fig 7-19: first fracture at
    # 3.1 % and 7.7 %); translational and rotational damping 0.01; soft-bonded side walls;
    # round welded ends; dt 0.01 at density 1 (thesis). Not in the text (Table 7-2 lost),
    # assumed: matrix cohesion 0.2 (stronger than both layers, so the layer fractures first),
    # dip 30 (so that "normal to the layer" and "parallel to sigma_1" differ by 30 deg; at dip
    # 10 they cannot be told apart within the claims' 15 deg), confining f = 0.01, the model
    # ~70k discs (470 x 150). quick: 80 x 24, layer 4 thick and 36 long.
    family: boudinage_pure_shear
    base:
      <<: *ch7_base
      packing: {width: 470.0, height: 150.0, r_min: 0.2, r_max: 1.0}
      geometry: {dip: 30.0, thickness: 20.0, ends: round_welded, length: 200.0}
      material: {young: 1.0, poisson: 0.3, density: 1.0, cohesion: 0.05, tan_phi: 0.6,
                 bond_detection_factor: 1.05, bond_model: brittle_beam, stiffness: 1.0,
                 viscosity: 0.1, cutoff: 1.0, rot_damping: 0.01, layer_double: true,
                 matrix: elastic, matrix_cohesion: 0.2, matrix_young: 1.0, damping: 0.01}
    presets:
      <<: *ch7_presets
      smoke:
        packing: {width: 40.0, height: 14.0}
        geometry: {thickness: 3.0, length: 16.0}
        material: {density: 16.0}
        loading: {strain_rate: 1.0e-3, t0: 100, t1: 200, final_strain: 0.05}
        run: {record_every: 50, events_every: 50, snapshot_every: 350, checkpoint_every: 0,
              progress_seconds: 5}
      quick:
        packing: {width: 80.0, height: 24.0}
        geometry: {thickness: 4.0, length: 36.0}
        material: {density: 16.0}
        loading: {strain_rate: 2.5e-4, t0: 500, t1: 1000, final_strain: 0.25}
        run: {record_every: 100, events_every: 100, snapshot_every: 1720, checkpoint_every: 0,
              progress_seconds: 30}
    preset_variants:
      smoke: [c0.05.s1]
    variants:
      c0.05.s1: {seed: 1, material: {cohesion: 0.05}}
      c0.15.s1: {seed: 1, material: {cohesion: 0.15}}
      c0.05.s2: {seed: 2, material: {cohesion: 0.05}}
      c0.15.s2: {seed: 2, material: {cohesion: 0.15}}
      c0.05.s3: {seed: 3, material: {cohesion: 0.05}}
      c0.15.s3: {seed: 3, material: {cohesion: 0.15}}

  ch7_matrix:
    # Fig 7-16 vs 7-17: the ductile-matrix counterpart of ch7_elastic (same geometry: dip 30,
    # round welded ends), c = 0.01 (c >= 0.05 does not fracture in the ductile matrix at quick),
    # 3 seeds. Compared with ch7_elastic in the fracture-orientation claims.
    family: boudinage_pure_shear
    base:
      <<: *ch7_base
      packing: {width: 470.0, height: 150.0, r_min: 0.2, r_max: 1.0}
      geometry: {dip: 30.0, thickness: 20.0, ends: round_welded, length: 200.0}
      material: {young: 1.0, poisson: 0.3, density: 1.0, cohesion: 0.01, tan_phi: 0.6,
                 bond_detection_factor: 1.05, bond_model: brittle_beam, stiffness: 1.0,
                 viscosity: 0.1, cutoff: 1.0, rot_damping: 0.01, layer_double: true}
    presets:
      <<: *ch7_presets
      smoke:
        packing: {width: 40.0, height: 14.0}
        geometry: {thickness: 3.0, length: 16.0}
        material: {density: 16.0}
        loading: {strain_rate: 1.0e-3, t0: 100, t1: 200, final_strain: 0.05}
        run: {record_every: 50, events_every: 50, snapshot_every: 350, checkpoint_every: 0,
              progress_seconds: 5}
      quick:
        packing: {width: 80.0, height: 24.0}
        geometry: {thickness: 4.0, length: 36.0}
        material: {density: 16.0}
        loading: {strain_rate: 2.5e-4, t0: 500, t1: 1000, final_strain: 0.25}
        run: {record_every: 100, events_every: 100, snapshot_every: 1720, checkpoint_every: 0,
              progress_seconds: 30}
    preset_variants:
      smoke: [ductile_d30.s1]
    variants:
      ductile_d30.s1: {seed: 1}
      ductile_d30.s2: {seed: 2}
      ductile_d30.s3: {seed: 3}

  ch7_double:
    # Figs 7-14, 7-15: double matrix (thesis appendix "DOUBLE MATRIX SETUP", 800 x 255): a round
    # welded layer (c = 0.01) inside an open band of elastic bonded matrix (c = 0.1, bonded to
    # the side walls) inside the quasi-viscous matrix. The band's thickness is not in the text:
    # 3 x the layer's assumed. One case (Fig 7-15); the thesis found no clear trend with c.
    family: boudinage_pure_shear
    base:
      <<: *ch7_base
      packing: {width: 800.0, height: 255.0, r_min: 0.2, r_max: 1.0}
      geometry: {dip: 10.0, thickness: 20.0, ends: round_welded, length: 640.0,
                 band_thickness: 60.0}
      material: {young: 1.0, poisson: 0.3, density: 1.0, cohesion: 0.01, tan_phi: 0.6,
                 bond_detection_factor: 1.05, bond_model: brittle_beam, stiffness: 1.0,
                 viscosity: 0.1, cutoff: 1.0, rot_damping: 0.01, layer_double: true,
                 matrix: double, matrix_cohesion: 0.1}
    presets:
      <<: *ch7_presets
      smoke:
        packing: {width: 40.0, height: 14.0}
        geometry: {thickness: 2.0, length: 32.0, band_thickness: 6.0}
        material: {density: 16.0}
        loading: {strain_rate: 1.0e-3, t0: 100, t1: 200, final_strain: 0.05}
        run: {record_every: 50, events_every: 50, snapshot_every: 350, checkpoint_every: 0,
              progress_seconds: 5}
      quick:
        packing: {width: 80.0, height: 24.0}
        geometry: {thickness: 4.0, length: 64.0, band_thickness: 12.0}
        material: {density: 16.0}
        loading: {strain_rate: 2.5e-4, t0: 500, t1: 1000, final_strain: 0.25}
        run: {record_every: 100, events_every: 100, snapshot_every: 1720, checkpoint_every: 0,
              progress_seconds: 30}
    variants:
      cm0.1_cl0.01: {}

  ch7_confining:
    # Figs 7-12, 7-13: confining-force series in the larger model (layer 80 wide, 1500 x 430,
    # as ch7_cohesion), dip 10, c = 0.01 (the series' cohesion is not in the text; c >= 0.075
    # does not fracture at quick), f = 0.01, 0.03, 0.06, 3 seeds. Text read as: low f tensile
    # fractures and torn boudins, f = 0.03 hybrid fractures and domino boudins, high f shear
    # fractures and asymmetric (slipped) boudins.
    family: boudinage_pure_shear
    base:
      <<: *ch7_base
      packing: {width: 1500.0, height: 430.0, r_min: 0.2, r_max: 1.0}
      geometry: {dip: 10.0, thickness: 80.0, ends: open}
      material: {young: 1.0, poisson: 0.3, density: 1.0, cohesion: 0.01, tan_phi: 0.6,
                 bond_detection_factor: 1.05, bond_model: brittle_beam, stiffness: 1.0,
                 viscosity: 0.1, cutoff: 1.0, rot_damping: 0.01, layer_double: true}
    presets:
      <<: *ch7_presets
      smoke:
        packing: {width: 40.0, height: 14.0}
        geometry: {thickness: 4.0}
        material: {density: 16.0}
        loading: {strain_rate: 1.0e-3, t0: 100, t1: 200, final_strain: 0.05}
        run: {record_every: 50, events_every: 50, snapshot_every: 350, checkpoint_every: 0,
              progress_seconds: 5}
      quick:
        packing: {width: 80.0, height: 24.0}
        geometry: {thickness: 6.0}
        material: {density: 16.0}
        loading: {strain_rate: 2.5e-4, t0: 500, t1: 1000, final_strain: 0.25}
        run: {record_every: 100, events_every: 100, snapshot_every: 1720, checkpoint_every: 0,
              progress_seconds: 30}
    preset_variants:
      smoke: [f0.06.s1]
    variants:
      f0.01.s1: {seed: 1, loading: {confining_stress: 0.01}}
      f0.03.s1: {seed: 1, loading: {confining_stress: 0.03}}
      f0.06.s1: {seed: 1, loading: {confining_stress: 0.06}}
      f0.01.s2: {seed: 2, loading: {confining_stress: 0.01}}
      f0.03.s2: {seed: 2, loading: {confining_stress: 0.03}}
      f0.06.s2: {seed: 2, loading: {confining_stress: 0.06}}
      f0.01.s3: {seed: 3, loading: {confining_stress: 0.01}}
      f0.03.s3: {seed: 3, loading: {confining_stress: 0.03}}
      f0.06.s3: {seed: 3, loading: {confining_stress: 0.06}}

  ch7_large:
    # Fig 7-9: the large model (1500 x 430, layer 80 wide as ch7_cohesion), dip 10, c = 0.075,
    # f = 0.03: asymmetric boudins from shear fractures that do not separate. 3 seeds.
    family: boudinage_pure_shear
    base:
      <<: *ch7_base
      packing: {width: 1500.0, height: 430.0, r_min: 0.2, r_max: 1.0}
      geometry: {dip: 10.0, thickness: 80.0, ends: open}
      material: {young: 1.0, poisson: 0.3, density: 1.0, cohesion: 0.075, tan_phi: 0.6,
                 bond_detection_factor: 1.05, bond_model: brittle_beam, stiffness: 1.0,
                 viscosity: 0.1, cutoff: 1.0, rot_damping: 0.01, layer_double: true}
      loading: {strain_rate: 4.0e-5, t0: 5000, t1: 10000, confining_stress: 0.03,
                wall_mass: 10.0, final_strain: 0.5}
    presets:
      <<: *ch7_presets
      smoke:
        packing: {width: 40.0, height: 14.0}
        geometry: {thickness: 4.0}
        material: {density: 16.0}
        loading: {strain_rate: 1.0e-3, t0: 100, t1: 200, final_strain: 0.05}
        run: {record_every: 50, events_every: 50, snapshot_every: 350, checkpoint_every: 0,
              progress_seconds: 5}
      quick:
        packing: {width: 80.0, height: 24.0}
        geometry: {thickness: 6.0}
        material: {density: 16.0}
        loading: {strain_rate: 2.5e-4, t0: 500, t1: 1000, final_strain: 0.25}
        run: {record_every: 100, events_every: 100, snapshot_every: 1720, checkpoint_every: 0,
              progress_seconds: 30}
    preset_variants:
      smoke: [c0.075_f0.03.s1]
    variants:
      c0.075_f0.03.s1: {seed: 1}
      c0.075_f0.03.s2: {seed: 2}
      c0.075_f0.03.s3: {seed: 3}
