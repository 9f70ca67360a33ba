# Material calibration (issue 4) and the end-to-end compression chain (issue 2). Model units.
scenes:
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

  # Quasi-viscous matrix (Abe & Urai 2012) under pure shear at four strain rates x three packing
  # seeds -> differential stress vs strain rate -> macroscopic viscosity (thesis: alpha = 0.1
  # gives 4.03 +/- 0.31). Left/right walls pull apart, top/bottom walls hold a confining stress
  # (the thesis's ch. 7 loading). materials.csv uses the preset's own size (r<rate>.s<seed>);
  # quick/paper also run ~0.7x and 0.5x of the preset's width (results/calibration/
  # viscous_resolution.csv).
  viscous_calibration:
    family: viscous_pure_shear
    base:
      seed: 1
      packing: {width: 40.0, height: 40.0, r_min: 0.2, r_max: 1.0}
      material: {young: 1.0, density: 1.0, stiffness: 1.0, viscosity: 0.1, cutoff: 1.0}
      loading: {strain_rate: 1.0e-3, t0: 1000, t1: 2000, confining_stress: 0.02,
                wall_mass: 1.0, final_strain: 0.08}
      run: {steps: 1, dt_factor: 0.2, newton_damping: 0.0, record_every: 50,
            events_every: 1000, snapshot_every: 0, vtk_every: 0, checkpoint_every: 0,
            keep_checkpoints: 1, progress_seconds: 30, max_steps: 2000000, max_wall_s: 86400}
      guards: {max_speed: 1.0}
    presets:
      smoke:
        packing: {width: 16.0, height: 16.0}
        loading: {final_strain: 0.02, t0: 500, t1: 1000}
        run: {progress_seconds: 5, record_every: 25}
      quick: {}
      paper:
        packing: {width: 80.0, height: 80.0}
        loading: {final_strain: 0.15}
    grids:
      - &viscous_rates
        name: "r{rate}.s{seed}"
        axes:
          seed: {key: seed, values: [1, 2, 3]}
          rate: {key: loading.strain_rate, values: [1.0e-4, 2.0e-4, 4.0e-4, 8.0e-4]}
      # resolution x seed study: square samples of width W (~W/1.2 discs across)
      - name: "w{w}.r{rate}.s{seed}"
        presets: [quick, paper]
        axes:
          w: {key: [packing.width, packing.height], values: []}
          seed: {key: seed, values: [1, 2, 3]}
          rate: {key: loading.strain_rate, values: [1.0e-4, 2.0e-4, 4.0e-4, 8.0e-4]}
        preset_values:
          quick: {w: [[28.0, 28.0], [20.0, 20.0]]}
          paper: {w: [[56.0, 56.0], [40.0, 40.0]]}

  # Experiment (docs/calibration.md): dashpot length (r1 + r2)/2 instead of r1 + r2, same
  # packings, rates and seeds.
  viscous_dashpot_half:
    extends: viscous_calibration
    base: {material: {dash_half: true}}
    grids: [*viscous_rates]

  # Experiment (docs/calibration.md): micro-viscosity x4 (alpha = 0.4), same packings, rates and
  # seeds: does the macroscopic slope scale with the dashpot? Part of the dashpot target.
  viscous_alpha_x4:
    extends: viscous_calibration
    base: {material: {viscosity: 0.4}}
    grids: [*viscous_rates]

  # Experiment (docs/calibration.md): disc density / 4 (inertial number / 2 at the same rate),
  # same packings, rates and seeds: is the rate dependence inertial? Part of the dashpot target.
  viscous_density_quarter:
    extends: viscous_calibration
    base: {material: {density: 0.25}}
    grids: [*viscous_rates]

  # The bonded (brittle) material of the chapters: ESyS-Particle's BrittleBeam as the thesis's
  # scripts ran it (bond_model esys_thesis: size-scaled constants, ESyS's combined failure
  # criterion with bending; no moments on broken bonds and new contacts, like ESyS's
  # RotFriction: rolling_resistance bonds_only; docs/bonds.md). Uniaxial tension (rows bonded
  # to the walls) -> tensile strength, Young's modulus; biaxial compression at several
  # confining stresses -> peak sigma_1 vs sigma_3 -> Mohr-Coulomb cohesion and friction angle
  # (thesis: phi = 24 +/- 0.8 deg, macro cohesion = 0.28 x micro cohesion, tensile strength ~
  # cohesion; ESyS 2.3.5 in the thesis's order on its own packings: phi 34.1 deg, UCS 0.0196,
  # cohesion 0.0052, tensile 0.0052). Confinements 0, 0.0025, 0.005 (ESyS's test: this material
  # is ~5x weaker than brittle_beam's). dt = 0.5 x the bonds' critical step (~0.07 at r_min 0.2,
  # above the thesis's 0.04: the size-scaled bonds are softer; strengths at 0.04 differ by ~5 %,
  # docs/bonds.md). quick/paper: three seeds x three resolutions (the preset's size, ~0.7x and
  # 0.5x of it); materials.csv uses the preset's own size (all seeds),
  # results/calibration/bonded_esys_thesis_resolution.csv all of them.
  bonded_calibration_tension:
    family: bonded_tension
    base:
      seed: 1
      packing: {width: 20.0, height: 40.0, r_min: 0.2, r_max: 1.0}
      material: {young: 1.0, poisson: 0.3, density: 1.0, cohesion: 0.01, tan_phi: 0.6,
                 bond_detection_factor: 1.05, bond_model: esys_thesis,
                 rolling_resistance: bonds_only, rot_damping: 0.01}
      loading: {strain_rate: 1.0e-4, t0: 0, t1: 1000, confining_stress: 0.0, wall_mass: 10.0}
      run: {steps: 20000, dt_factor: 0.5, newton_damping: 0.2, record_every: 50,
            events_every: 50, snapshot_every: 0, vtk_every: 0, checkpoint_every: 0,
            keep_checkpoints: 1, progress_seconds: 30, max_steps: 2000000, max_wall_s: 86400}
      guards: {max_speed: 1.0}
    presets:
      smoke:
        packing: {width: 10.0, height: 20.0}
        run: {record_every: 25, events_every: 25, progress_seconds: 5}
      quick: {}
      paper:
        packing: {width: 40.0, height: 80.0}
        loading: {strain_rate: 5.0e-5}
        run: {steps: 40000}
    variants:
      c0.01: {}  # the preset's size, seed 1
    grids:
      - &bonded_sizes_own  # the preset's size, the other seeds
        name: "w{w}_seed{seed}"
        presets: [quick, paper]
        axes:
          w: {key: [packing.width, packing.height], values: []}
          seed: {key: seed, values: [2, 3]}
        preset_values:
          quick: {w: [[20.0, 40.0]]}
          paper: {w: [[40.0, 80.0]]}
      - &bonded_sizes_small  # ~0.7x and 0.5x of it, three seeds
        name: "w{w}_seed{seed}"
        presets: [quick, paper]
        axes:
          w: {key: [packing.width, packing.height], values: []}
          seed: {key: seed, values: [1, 2, 3]}
        preset_values:
          quick: {w: [[14.0, 28.0], [10.0, 20.0]]}
          paper: {w: [[28.0, 56.0], [20.0, 40.0]]}
  bonded_calibration_biaxial:
    extends: bonded_calibration_tension
    family: bonded_biaxial
    base:
      # confined samples need ~10 % strain to reach their peak: 2e-4 (smooth curves at this rate)
      # (at dt ~0.07 20000 steps are ~0.28 strain: every peak is reached)
      loading: {strain_rate: 2.0e-4, t0: 1000, t1: 2000, confining_stress: 0.0, wall_mass: 10.0}
      run: {steps: 20000}
    presets:
      smoke:
        run: {steps: 20000}
      quick:
        run: {steps: 20000}
      paper:
        loading: {strain_rate: 1.0e-4}
        run: {steps: 40000}
    grids:
      - name: "s{s}"
        axes:
          s: &confinements {key: loading.confining_stress, values: [0.0, 0.0025, 0.005]}
        preset_values:
          smoke: {s: [0.0, 0.0025, 0.005, 0.01]}
      - {<<: *bonded_sizes_own, name: "w{w}_seed{seed}_s{s}",
         axes: {w: {key: [packing.width, packing.height], values: []},
                seed: {key: seed, values: [2, 3]}, s: *confinements}}
      - {<<: *bonded_sizes_small, name: "w{w}_seed{seed}_s{s}",
         axes: {w: {key: [packing.width, packing.height], values: []},
                seed: {key: seed, values: [1, 2, 3]}, s: *confinements}}

  # The previous material, kept selectable so the change is measurable (materials.csv has both):
  # bond_model brittle_beam (ESyS BrittleBeam constants with 2D mode set first: pi E, pi C, no
  # size scaling; YADE's tension/shear breaking, no bending failure), moments on every contact;
  # confinements 0, 0.01, 0.02; 3 seeds (smoke: 1) at the preset's size.
  bonded_brittle_beam_tension:
    extends: bonded_calibration_tension
    base: {material: {bond_model: brittle_beam, rolling_resistance: all_contacts}}
    grids: [&seeds_1_3 {name: "seed{seed}", axes: {seed: {key: seed, values: [1, 2, 3]}},
                        preset_values: {smoke: {seed: [1]}}}]
  bonded_brittle_beam_biaxial:
    extends: bonded_calibration_biaxial
    base:
      material: {bond_model: brittle_beam, rolling_resistance: all_contacts}
      run: {steps: 80000}
    presets:
      smoke: {run: {steps: 60000}}
      quick: {run: {steps: 80000}}
      paper: {run: {steps: 160000}}
    grids: [&seeds_confinements_bb
            {name: "seed{seed}_s{s}",
             axes: {seed: {key: seed, values: [1, 2, 3]},
                    s: {key: loading.confining_stress, values: [0.0, 0.01, 0.02]}},
             preset_values: {smoke: {seed: [1]}}}]

  # Experiments on the brittle_beam material (docs/calibration.md): contact moments on intact
  # bonds only (rolling resistance bonds_only), and moments limited by etaRoll = 0.1; 3 seeds
  # (smoke: 1) at the preset's size, against bonded_brittle_beam_*.
  bonded_rolling_tension:
    extends: bonded_brittle_beam_tension
    base: {material: {rolling_resistance: bonds_only}}
    grids: [*seeds_1_3]
  bonded_rolling_biaxial:
    extends: bonded_brittle_beam_biaxial
    base: {material: {rolling_resistance: bonds_only}}
    grids: [*seeds_confinements_bb]
  bonded_etaroll_tension:
    extends: bonded_brittle_beam_tension
    base: {material: {eta_roll: 0.1}}
    grids: [*seeds_1_3]
  bonded_etaroll_biaxial:
    extends: bonded_brittle_beam_biaxial
    base: {material: {eta_roll: 0.1}}
    grids: [*seeds_confinements_bb]

  # Stability of the bonded material at its extremes (issue 4 item 7; rule dem_extremes ->
  # results/benchmarks/dem_extremes.csv): the smoke-size biaxial sample (10 x 20, confining 0.01)
  # at every preset, the chapters' material (esys_thesis: dt ~0.09 at fraction 0.5), loaded at
  # 1e-4 so that bonds break within ~0.1 strain (brittle_beam's table, at 1e-3 and its 10x
  # smaller dt, the same strain: docs/benchmarks/dem_extremes_brittle_beam.csv), cohesion 1e-4..1, walls 100 and 1e4 x
  # stiffer, dt 0.1..0.9 of the critical step predicted from the packing's bonds and one above
  # it; the same model time in every case (12000 steps at dt fraction 0.5, t0/t1 and steps
  # scaled by 0.5 / fraction). A probe: each case is a run whose failure is its outcome
  # (stable / refused / diverged), recorded in outcome.json.
  dem_extremes:
    extends: bonded_calibration_biaxial
    probe: true
    base:
      packing: {width: 10.0, height: 20.0}
      loading: {strain_rate: 1.0e-4, confining_stress: 0.01}
      run: {record_every: 100, events_every: 100, progress_seconds: 60}
    presets:
      smoke: {run: {record_every: 100, events_every: 100, progress_seconds: 60}}
      paper: {packing: {width: 10.0, height: 20.0}, loading: {strain_rate: 1.0e-4}}
    variants:
      base: &dt05 {material: {cohesion: 0.01, wall_young_factor: 1.0},
                   loading: {t0: 500, t1: 1000}, run: {dt_factor: 0.5, steps: 12000}}
      cohesion_1e-4: {<<: *dt05, material: {cohesion: 1.0e-4}}
      cohesion_1e-3: {<<: *dt05, material: {cohesion: 1.0e-3}}
      cohesion_0.1: {<<: *dt05, material: {cohesion: 0.1}}
      cohesion_1: {<<: *dt05, material: {cohesion: 1.0}}
      stiff_walls_100: {<<: *dt05, material: {cohesion: 0.01, wall_young_factor: 100.0}}
      stiff_walls_1e4: {<<: *dt05, material: {cohesion: 0.01, wall_young_factor: 10000.0}}
      dt_0.1: {loading: {t0: 2500, t1: 5000}, run: {dt_factor: 0.1, steps: 60000}}
      dt_0.3: {loading: {t0: 833, t1: 1666}, run: {dt_factor: 0.3, steps: 20000}}
      dt_0.7: {loading: {t0: 357, t1: 714}, run: {dt_factor: 0.7, steps: 8571}}
      dt_0.9: &dt09 {loading: {t0: 277, t1: 555}, run: {dt_factor: 0.9, steps: 6667}}
      dt_1.2_above_critical: {loading: {t0: 208, t1: 416}, run: {dt_factor: 1.2, steps: 5000}}
      cohesion_1e-4_dt_0.9: {<<: *dt09, material: {cohesion: 1.0e-4}}
      cohesion_1_dt_0.9: {<<: *dt09, material: {cohesion: 1.0}}
      cohesion_1_stiff_walls_1e4_dt_0.9: {<<: *dt09,
                                          material: {cohesion: 1.0, wall_young_factor: 10000.0}}
