# An example scenario matrix for `pml-sumo evaluate --config eval/matrix_example.yaml --out DIR`.
# Every key is optional (defaults in pml_sumo.eval.scenario.Matrix); unknown keys are errors.
towns: [village, bridges]          # built-in or imported town names
tracks: [A, B, C]                  # straight, one turn, two turns
lanes: all                         # or a list of lane-variant indices, e.g. [0, 2]
agents: [mp, oracle-pml]           # empty or missing: mp, pml, oracle-pml, bc (skipping unavailable)
seeds: [0, 1]
perturbations:
  - none                           # a preset name ...
  - mask-flip
  - steer-noise
  - delay
  - "fast:speed_kmh=60"            # ... NAME:key=value,... ...
  - {name: narrow, lane_width_m: 3.0, speed_kmh: 40}   # ... or a mapping of Perturbation fields
corl2017: true                     # add 25 straight + 25 one-turn episodes per corl town
corl_towns: [village, bridges]
agent_options:                     # keyword arguments per agent
  oracle-pml: {horizon_steps: 4}
max_egos_per_session: 16
dynamics: [kinematic, single-track]  # what moves the egos (agents still imagine kinematically)
speed_profile: constant            # or curvature-limited (slows for turns, <= 3 m/s^2 lateral)
start: random                      # seeded offset within +-0.5 m, heading within +-3 deg; or ideal
