# The default small study (scripts/study.sh with no config): every part of the report on 500-disc
# specimens, 19 biaxial runs of about 70 s each on one core, about 12 minutes on 2 cores.
# full.yaml is the source's study at 1,500 discs (issue #15), source.yaml the same at size under the
# equilibrium driver with its results kept (issue #24); tiny.yaml the test sweep.
# Numbers are read as floats: write 1.0e+7 or 10000000 (PyYAML reads 10e6 as a string).
name: default small study
out: out/study               # results folder, relative to the repository
report: ""                   # the report (empty: OUT/report.md); its figures go into a folder of its name
report_head: ""              # hand-written text put before the results (source.yaml: docs/study.md's)
bin: build/examples          # biaxial, localization, envelope, mh_properties (scripts/study.sh sets it)
threads: 1                   # OpenMP threads per biaxial run (--threads); the runs fill the cores
checkpoint_every: 0          # axial strain between checkpoints (0: none); an interrupted run resumes from one
keep: ""                     # kept results, tracked (e.g. benchmarks/results/study/NAME): each finished job's small
                             # files are stored there, and a job found there with the same options is restored
                             # instead of run (workflows/study/scripts/keep_results.py); empty: none
# Every condition is run for each combination of the next four lists (a "variant"). A part
# (envelopes, map, bands, an entry of runs) may give its own `sizes` and `seeds`; a part may also be
# a list of such entries (source.yaml: envelopes at two seeds).
sizes: [500]                 # --particles
seeds: [1]                   # --seed
strain_rates: [0.0625]       # --strain-rate (1/s); or instead `loadings`: named option sets, e.g.
                             #   loadings: {small_increments: {loading: equilibrium, strain-increment: 2.5e-5, ...}}
max_strain: 0.15             # --max-strain; E (10 %) needs at least 0.10
policies:                    # named sets of biaxial options (the bond law's open choices, phase policy; `no-bonds: true`: a flag)
  calibrated: {phase: paper, post-failure: stiff_debris, thickness: bridge, bond-order: consolidate_then_bond}
envelopes:                   # one Mohr-Coulomb fit per (T, sigma_w) over these confining pressures
  confining: [5.0e+5, 1.0e+6, 2.0e+6]
  conditions:                # (T in K, sigma_w in Pa)
    - [274, 1.0e+7]
    - [278, 1.0e+7]
    - [283, 1.0e+7]
    - [274, 5.0e+6]
    - [274, 2.0e+7]
map:                         # band-type map: every (T, sigma_w) pair at one confining pressure
  confining: 1.0e+6
  temperatures: [274, 278, 283]      # the grid temperatures x water_pressures, or `points: [[T, w], ...]`
  water_pressures: [5.0e+6, 1.0e+7, 2.0e+7]
  beyond_equilibrium_policies:   # named option sets: the map points with T > T_eq(sigma_w) (mh_properties) are
    # run again under each, as a variant of their own (the phase policies differ only beyond the line)
    signed: {phase: signed, post-failure: stiff_debris, thickness: bridge, bond-order: consolidate_then_bond}
# bands: {sizes: [24000], confining: 1.0e+6, conditions: [[T, w], ...]}   # band cases (source.yaml)
runs: []                     # single extra runs: {temperature, water_pressure, confining, why}
band_state: E                # the state whose band type classifies a run (the latest one if not reached)
band_states: CDE             # states whose band thickness and inclination are reported
# cost: {seconds_per_disc_step, shear_steps_to_10_percent: {N: steps}, seconds_per_disc_before_shear}
#   what scripts/study.sh --plan estimates CPU hours from (measured numbers: source.yaml)
resources:                   # per job, for Slurm (docs/study.md: measured 69 s, 27 MB for one biaxial run)
  biaxial: {mem_mb: 200, runtime: 10}      # runtime in minutes
  localization: {mem_mb: 200, runtime: 5}
  envelope: {mem_mb: 100, runtime: 2}
