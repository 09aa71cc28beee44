# The source's study (issue #15, item 3): envelopes at sigma_3' = 0.5, 1, 2 MPa for 274, 278, 283 K at
# sigma_w = 10 MPa and for 5 and 20 MPa at 274 K; a band-type map of 24 (T, sigma_w) points at
# sigma_3' = 1 MPa on both sides of the equilibrium line (T_eq = 279.0, 281.8, 284.7, 287.5 K at 5, 10,
# 15, 20 MPa). The project's calibrated specimen (1,500 discs, 0.0625 1/s, to 15 %): 34 biaxial runs of
# about 155 s each on one core. Not quasi-static at that size and rate (docs/calibration.md); the
# study at size is source.yaml, whose report is docs/study.md. This one's: results/study/report.md.
#   bash scripts/study.sh workflows/study/full.yaml            # here, both cores
#   bash scripts/study.sh --slurm workflows/study/full.yaml    # through Slurm
# config.yaml explains every key.
name: the source's study (T, sigma_w)
out: results/study
report: ""
report_head: ""
bin: build/examples
threads: 1
checkpoint_every: 0.01       # a stopped run (time limit, preemption) resumes from its last 1 % of strain
sizes: [1500]
seeds: [1]
strain_rates: [0.0625]
max_strain: 0.15
policies:
  calibrated: {phase: paper, post-failure: stiff_debris, thickness: bridge, bond-order: consolidate_then_bond}
envelopes:
  confining: [5.0e+5, 1.0e+6, 2.0e+6]
  conditions:
    - [274, 1.0e+7]
    - [278, 1.0e+7]
    - [283, 1.0e+7]
    - [274, 5.0e+6]
    - [274, 2.0e+7]
map:
  confining: 1.0e+6
  temperatures: [274, 276, 278, 280, 283, 286]
  water_pressures: [5.0e+6, 1.0e+7, 1.5e+7, 2.0e+7]
  beyond_equilibrium_policies:   # the points beyond T_eq again under these (the phase policies differ only there)
    signed: {phase: signed, post-failure: stiff_debris, thickness: bridge, bond-order: consolidate_then_bond}
runs: []
band_state: E
band_states: CDE
resources:                   # measured: 155 s and 34 MB for one biaxial run, 9 s and 32 MB for localization
  biaxial: {mem_mb: 500, runtime: 30}
  localization: {mem_mb: 500, runtime: 10}
  envelope: {mem_mb: 100, runtime: 2}
