# The source's study at size (issue #24): every run under the equilibrium driver's small increments
# (the full-size test's loading, docs/biaxial.md 'Loading'), its small results kept in the repository.
#   bash scripts/study.sh --plan workflows/study/source.yaml     # what it holds, what is kept, CPU hours
#   bash scripts/study.sh workflows/study/source.yaml            # run what is missing, here on both cores
#   bash scripts/study.sh --slurm workflows/study/source.yaml    # the same through Slurm
# A run whose results are under `keep` with the same options is restored, not rerun; each finished
# run is stored there at once (git add it). config.yaml explains every key.
name: the source's study at size
out: results/source
keep: benchmarks/results/study/source
report: docs/study.md
report_head: workflows/study/study_head.md
bin: build/examples
threads: 1
checkpoint_every: 0.01
max_strain: 0.10             # E is at 10 %; the residual is the mean q over 5-10 % (spec section 9)
seeds: [1]
loadings:                    # the full-size test's loading (--preset full-size without its size)
  small_increments: {loading: equilibrium, move: affine, strain-increment: 2.5e-5, max-increment: 2.0e-4,
                     sample-strain: 2.0e-4, consolidation-rate: 0.125}
policies:
  calibrated: {phase: paper, post-failure: stiff_debris, thickness: bridge, bond-order: consolidate_then_bond}
envelopes:
  - sizes: [6000]
    confining: [5.0e+5, 1.0e+6, 2.0e+6]
    conditions: [[274, 1.0e+7], [278, 1.0e+7], [283, 1.0e+7], [274, 5.0e+6], [274, 2.0e+7]]
  - sizes: [6000]            # a second specimen for the seed-to-seed scatter
    seeds: [2]
    confining: [5.0e+5, 1.0e+6, 2.0e+6]
    conditions: [[274, 1.0e+7]]
map:
  - sizes: [6000]            # 12 points; T_eq = 279.0, 281.8, 287.5 K at 5, 10, 20 MPa
    confining: 1.0e+6
    temperatures: [274, 278, 283, 286]
    water_pressures: [5.0e+6, 1.0e+7, 2.0e+7]
    beyond_equilibrium_policies:
      signed: {phase: signed, post-failure: stiff_debris, thickness: bridge, bond-order: consolidate_then_bond}
  - sizes: [6000]
    seeds: [2]
    confining: 1.0e+6
    points: [[274, 5.0e+6], [278, 1.0e+7], [283, 1.0e+7], [286, 2.0e+7]]
bands:                       # the source's size, with the localization at C, D and E
  sizes: [24000]
  confining: 1.0e+6
  conditions: [[274, 5.0e+6], [274, 1.0e+7], [283, 1.0e+7]]
runs: []
band_state: E
band_states: CDE
cost:                        # the dry run's estimate (scripts/study.sh --plan), measured at 274 K / 10 MPa / 1 MPa, seed 1
  seconds_per_disc_step: 4.2e-8          # one core: 1,500 discs 4.1e-8, 6,000 discs 4.3e-8 (c922b5d)
  shear_steps_to_10_percent: {1500: 3.63e+6, 6000: 5.70e+6, 24000: 8.63e+6}   # 6,000: mean of seeds 1-4 (5.1-7.0 M), benchmarks/results/equilibrium
  seconds_per_disc_before_shear: 0.01    # generation and consolidation: 6,000 discs 38 s on one core
resources:                   # Slurm: a 6,000-disc run about 30 min on one core, a 24,000-disc one about 2.5 h
  biaxial: {mem_mb: 1000, runtime: 300}
  localization: {mem_mb: 1000, runtime: 30}
  envelope: {mem_mb: 100, runtime: 2}
