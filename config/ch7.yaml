# Chapter 7 (issue 6): oblique boudinage under pure shear, DEM only, model units.
scenes:
  # Issue 6 / thesis ch. 7: oblique boudinage under pure shear, "ductile matrix" setup (DEM only,
  # model units; scenes/ch7.py). A brittle bonded layer (ESyS BrittleBeam as the thesis ran it:
  # bond_model esys_thesis, no moments on broken bonds, docs/bonds.md; the previous material is
  # bond_model brittle_beam with rolling_resistance all_contacts (docs/results/ch7: before/after);
  # micro cohesion `material.cohesion`, tan phi 0.6) dipping `geometry.dip` degrees down to the
  # right through the centre of a quasi-viscous matrix (alpha 0.1, k 1, rotational damping 0.01).
  # Side walls move apart (each at W eps_d: strain_rate = 2 eps_d = 4e-5 in the thesis, ramp
  # t0..t1); top/bottom walls push with confining_stress (the thesis's confining force f) x the
  # current side-wall distance. Steps from final_strain (thesis nt formula). dt = dt_factor x
  # r_min sqrt(density/young): paper 0.2 x 0.2 = 0.04 at density 1, the thesis's (brittle_beam's
  # unscaled bending needs dt_factor 0.05: its critical estimate for r = 0.2 discs is 0.014).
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
    base:
      seed: 1
      packing: {width: 800.0, height: 250.0, r_min: 0.2, r_max: 1.0}
      geometry: {dip: 10.0, thickness: 20.0, ends: open}
      material: {young: 1.0, poisson: 0.3, density: 1.0, cohesion: 0.1, tan_phi: 0.6,
                 bond_detection_factor: 1.05, bond_model: esys_thesis,
                 rolling_resistance: bonds_only, stiffness: 1.0,
                 viscosity: 0.1, cutoff: 1.0, rot_damping: 0.01, layer_double: true}
      loading: {strain_rate: 4.0e-5, t0: 5000, t1: 10000, confining_stress: 0.01,
                wall_mass: 10.0, final_strain: 0.5}
      run: {steps: 1, dt_factor: 0.05, newton_damping: 0.0, record_every: 500,
            events_every: 500, snapshot_every: 25000, vtk_every: 0, checkpoint_every: 100000,
            keep_checkpoints: 1, progress_seconds: 60, max_steps: 3000000, max_wall_s: 172800}
      guards: {max_speed: 1.0}
      # the quasi-viscous matrix stepped in numba outside YADE (issue 15; equivalent to the
      # YADE-side hook, docs/results/ch7/matrix_stepper.md): yade_hook keeps every disc in YADE
      matrix: {stepper: numba}
    presets:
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
      # the thesis's dt 0.04 at density 1: accepted with the esys_thesis bonds (softer,
      # size-scaled bending: critical step ~0.14 for r = 0.2), refused with brittle_beam's (0.014)
      paper: {run: {dt_factor: 0.2}}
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
    extends: ch7_structure
    base:
      packing: {width: 1500.0, height: 430.0}
      geometry: {thickness: 80.0}
    presets:
      smoke: {geometry: {thickness: 4.0}}
      quick: {geometry: {thickness: 6.0}}
    preset_variants:
      smoke: [c0.002.s1]
    grids:
      - name: "c{c}.s{seed}"
        axes:
          seed: &seeds {key: seed, values: [1, 2, 3]}
          c: {key: material.cohesion, values: [0.002, 0.005, 0.075, 0.1]}

  ch7_rotation:
    # Figs 7-20, 7-21, Table 7-4 (dip part): block rotation for c = 0.01 (3 seeds) and 0.015
    # (1 seed) at dip 5, 10, 15 degrees, open ends.
    extends: ch7_structure
    base:
      material: {cohesion: 0.01}
    preset_variants:
      smoke: [c0.01_d10.s1]
    grids:
      - &rotation_grid
        name: "c{c}_d{dip}.s{seed}"
        axes:
          c: {key: material.cohesion, values: [0.01]}
          seed: *seeds
          dip: {key: geometry.dip, values: [5.0, 10.0, 15.0]}
      - {<<: *rotation_grid, axes: {c: {key: material.cohesion, values: [0.015]},
                                    seed: {key: seed, values: [1]},
                                    dip: {key: geometry.dip, values: [5.0, 10.0, 15.0]}}}

  ch7_ends:
    # Fig 7-22: layer ends (c = 0.01, dip 10); welded layers are 0.8 of the model width long;
    # seeds 2, 3 for the layer-end claim (C7-ends-square: one run per point needs 3 seeds)
    extends: ch7_structure
    base:
      material: {cohesion: 0.01}
      geometry: {length: 640.0}
    presets:
      smoke: {geometry: {length: 32.0}}
      quick: {geometry: {length: 64.0}}
    preset_variants:
      smoke: [square_welded]
    grids:
      - name: "{ends}"
        axes:
          ends: &ends {key: geometry.ends, values: [open, round_welded, square_welded]}
      - name: "{ends}.s{seed}"
        axes:
          seed: {key: seed, values: [2, 3]}
          ends: *ends

  ch7_fidelity:
    # Issue 6 item 5 ("what quick loses"): the thesis's pinch-and-swell (c = 0.1, f = 0.015) and
    # torn (c = 0.15, f = 0.01) cases of ch7_structure, and c = 0.01 (torn at quick,
    # ch7_rotation c0.01_d10.s1), at the quick size, loaded 4x slower
    # (strain_rate 6.25e-5 instead of 2.5e-4, closer to the thesis's 4e-5; same mass scaling,
    # so 4x the steps). Compared with the ch7_structure quick runs in ch7_fidelity.csv; its own
    # target (ch7_fidelity), not part of the quick chapter budget (paper: one case; paper is its
    # own reference).
    extends: ch7_structure
    presets:
      smoke:
        loading: {strain_rate: 2.5e-4}
        run: {record_every: 200, events_every: 200, snapshot_every: 1400}
      quick:
        loading: {strain_rate: 6.25e-5}
        run: {record_every: 400, events_every: 400, snapshot_every: 6880, progress_seconds: 60}
    preset_variants:
      smoke: [c0.15_f0.01]
      paper: [c0.15_f0.01]
    variants:
      c0.1_f0.015: {material: {cohesion: 0.1}, loading: {confining_stress: 0.015}}
      c0.15_f0.01: {material: {cohesion: 0.15}, loading: {confining_stress: 0.01}}
      # a case that is torn at quick (= ch7_rotation c0.01_d10.s1, 4x slower)
      c0.01_f0.01: {material: {cohesion: 0.01}, loading: {confining_stress: 0.01}}

  ch7_matrix:
    # Fig 7-16 vs 7-17: the ductile-matrix counterpart of ch7_elastic (same geometry: dip 30,
    # round welded ends), c = 0.01 (c >= 0.05 does not fracture in the ductile matrix at quick),
    # 3 seeds. Compared with ch7_elastic in the fracture-orientation claims.
    extends: ch7_structure
    base:
      packing: {width: 470.0, height: 150.0}
      geometry: {dip: 30.0, thickness: 20.0, ends: round_welded, length: 200.0}
      material: {cohesion: 0.01}
    presets:
      smoke: {geometry: {length: 16.0}}
      quick: {geometry: {length: 36.0}}
    preset_variants:
      smoke: [ductile_d30.s1]
    grids:
      - name: "ductile_d30.s{seed}"
        axes: {seed: *seeds}

  ch7_elastic:
    # Figs 7-17, 7-19: elastic (bonded) matrix, thesis appendix "ELASTIC SETUP": every disc
    # bonded, matrix bonds (and matrix-layer bonds) E1 = 1, C1 = matrix_cohesion; layer bonds
    # E2 = 1 (no E contrast: the Fig 7-17 case), C2 = 0.05 or 0.15 (Fig 7-19: first fracture at
    # 3.1 % and 7.7 %); translational and rotational damping 0.01; soft-bonded side walls;
    # round welded ends; dt 0.01 at density 1 (thesis). Not in the text (Table 7-2 lost),
    # assumed: matrix cohesion 0.2 (stronger than both layers, so the layer fractures first),
    # dip 30 (so that "normal to the layer" and "parallel to sigma_1" differ by 30 deg; at dip
    # 10 they cannot be told apart within the claims' 15 deg), confining f = 0.01, the model
    # ~70k discs (470 x 150). quick: 80 x 24, layer 4 thick and 36 long. Same geometry as
    # ch7_matrix, its ductile counterpart.
    extends: ch7_matrix
    base:
      material: {cohesion: 0.05, matrix: elastic, matrix_cohesion: 0.2, matrix_young: 1.0,
                 damping: 0.01}
    preset_variants:
      smoke: [c0.05.s1]
    grids:
      - name: "c{c}.s{seed}"
        axes:
          seed: *seeds
          c: {key: material.cohesion, values: [0.05, 0.15]}

  ch7_double:
    # Figs 7-14, 7-15: double matrix (thesis appendix "DOUBLE MATRIX SETUP", 800 x 255): a round
    # welded layer (c = 0.01) inside an open band of elastic bonded matrix (c = 0.1, bonded to
    # the side walls) inside the quasi-viscous matrix. The band's thickness is not in the text:
    # 3 x the layer's assumed. One case (Fig 7-15); the thesis found no clear trend with c.
    extends: ch7_structure
    base:
      packing: {width: 800.0, height: 255.0}
      geometry: {ends: round_welded, length: 640.0, band_thickness: 60.0}
      material: {cohesion: 0.01, matrix: double, matrix_cohesion: 0.1}
    presets:
      smoke: {geometry: {thickness: 2.0, length: 32.0, band_thickness: 6.0}}
      quick: {geometry: {length: 64.0, band_thickness: 12.0}}
    variants:
      cm0.1_cl0.01: {}

  ch7_confining:
    # Figs 7-12, 7-13: confining-force series in the larger model (layer 80 wide, 1500 x 430,
    # as ch7_cohesion), dip 10, c = 0.01 (the series' cohesion is not in the text; c >= 0.075
    # does not fracture at quick), f = 0.01, 0.03, 0.06, 3 seeds. Text read as: low f tensile
    # fractures and torn boudins, f = 0.03 hybrid fractures and domino boudins, high f shear
    # fractures and asymmetric (slipped) boudins.
    extends: ch7_cohesion
    base:
      material: {cohesion: 0.01}
    preset_variants:
      smoke: [f0.06.s1]
    grids:
      - name: "f{f}.s{seed}"
        axes:
          seed: *seeds
          f: {key: loading.confining_stress, values: [0.01, 0.03, 0.06]}

  ch7_large:
    # Fig 7-9: the large model (1500 x 430, layer 80 wide as ch7_cohesion), dip 10, c = 0.075,
    # f = 0.03: asymmetric boudins from shear fractures that do not separate. 3 seeds.
    extends: ch7_cohesion
    base:
      material: {cohesion: 0.075}
      loading: {confining_stress: 0.03}
    preset_variants:
      smoke: [c0.075_f0.03.s1]
    grids:
      - name: "c0.075_f0.03.s{seed}"
        axes: {seed: *seeds}
