# The calibration's finalists at size (issue #36, item 3; docs/calibration.md section 7): the
# screen's best candidates and today's defaults on 6,000 discs, seeds 1 and 2, the five envelope
# conditions of the source's study, sigma_3' = 0.5 / 1 / 2 MPa, to 10 %, under the study's small
# increments, the specimen confined at 0.015625 1/s: half the screen's rate for a specimen twice as
# high (at 1,500 discs halving 0.03125 changed the bonds the confinement breaks by at most 0.6
# points; docs/calibration.md section 7). The finalists as the screen stands: btc_stiff, the one
# candidate with phi peak below phi residual at both temperatures that still softens at every
# sigma_3', and today's defaults as the reference. Run it one candidate at a
# time, so that a stopped run leaves whole candidates:
#   bash scripts/study.sh --plan workflows/calibration/finalists.yaml           # what it holds and costs
#   bash benchmarks/calibration/screen.sh workflows/calibration/finalists.yaml btc_stiff today
# Every finished run is kept under `keep` (git add it); the scorecards come from
# `calibration score` / `calibration compare` over the kept folders.
name: calibration finalists (6,000 discs, 2 seeds, five conditions)
out: out/calibration/finalists
keep: benchmarks/results/calibration/finalists
report: ""
bin: build/examples
threads: 1
checkpoint_every: 0.01
max_strain: 0.10             # E at 10 %; the residual is the mean q over 5-10 % (spec section 9)
sizes: [6000]
seeds: [1, 2]
loadings:
  small_increments: {loading: equilibrium, move: affine, strain-increment: 2.5e-5, max-increment: 2.0e-4,
                     sample-strain: 2.0e-4, consolidation-rate: 0.015625}
policies:                    # in the order to run them
  btc_stiff: {phase: paper, post-failure: stiff_debris, thickness: bridge, bond-order: bond_then_consolidate}
  today: {phase: paper, post-failure: stiff_debris, thickness: bridge, bond-order: consolidate_then_bond}
envelopes:
  confining: [5.0e+5, 1.0e+6, 2.0e+6]
  conditions: [[274, 1.0e+7], [278, 1.0e+7], [283, 1.0e+7], [274, 5.0e+6], [274, 2.0e+7]]
runs: []
band_state: E
band_states: E
cost:                        # as source.yaml (6,000 discs, one core, c922b5d)
  seconds_per_disc_step: 4.2e-8
  shear_steps_to_10_percent: {6000: 5.70e+6}
  seconds_per_disc_before_shear: 0.01
resources:
  biaxial: {mem_mb: 1000, runtime: 300}
  localization: {mem_mb: 1000, runtime: 30}
  envelope: {mem_mb: 100, runtime: 2}
