# The default small study (scripts/study.sh with no config): every part of the report on 500-disc
# specimens, 19 biaxial runs of about 70 s each on one core, about 12 minutes on 2 cores.
# full.yaml is the source's study (issue #15, item 3); tiny.yaml the test sweep.
# Numbers are read as floats: write 1.0e+7 or 10000000 (PyYAML reads 10e6 as a string).
name: default small study
out: out/study               # results folder, relative to the repository
report: ""                   # the report (empty: OUT/report.md); its figures go into a folder of its name
report_head: ""              # hand-written text put before the results (full.yaml: docs/study.md's)
bin: build/examples          # biaxial, localization, envelope, mh_properties (scripts/study.sh sets it)
threads: 1                   # OpenMP threads per biaxial run (--threads); the runs fill the cores
checkpoint_every: 0          # axial strain between checkpoints (0: none); an interrupted run resumes from one
# Every condition is run for each combination of the next four lists (a "variant").
sizes: [500]                 # --particles
seeds: [1]                   # --seed
strain_rates: [0.0625]       # --strain-rate (1/s)
max_strain: 0.15             # --max-strain; E (10 %) needs at least 0.10
policies:                    # named sets of biaxial options (the bond law's open choices, phase policy)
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
  temperatures: [274, 278, 283]
  water_pressures: [5.0e+6, 1.0e+7, 2.0e+7]
  beyond_equilibrium_policies:   # named option sets: the map points with T > T_eq(sigma_w) (mh_properties) are
    # run again under each, as a variant of their own (the phase policies differ only beyond the line)
    signed: {phase: signed, post-failure: stiff_debris, thickness: bridge, bond-order: consolidate_then_bond}
runs: []                     # single extra runs: {temperature, water_pressure, confining, why}
band_state: E                # the state whose band type classifies a run (the latest one if not reached)
band_states: CDE             # states whose band thickness and inclination are reported
resources:                   # per job, for Slurm (docs/study.md: measured 69 s, 27 MB for one biaxial run)
  biaxial: {mem_mb: 200, runtime: 10}      # runtime in minutes
  localization: {mem_mb: 200, runtime: 5}
  envelope: {mem_mb: 100, runtime: 2}
