# Evolved EASY4 controller: SABRE in fixed-structure mode (parameters only), seed 1, from
# graphs/easy4_cpg.yml, 2000 evaluations, made by
#   python benchmarks/locomotion/run_locomotion.py --seeds 3 --budget-evals 2000 --population 20
# (2026-12-13 under mujoco 4.0.1, where it scored 8.442; the overall best of that run;
# docs/results.md#locomotion).
# Figures below measured under mujoco 4.1.0 (2026-12-17; bolero eval easy4_evolved.yml and
# bolero eval easy4_evolved.yml --robust 5 / --robust 20); another MuJoCo release moves them.
# It is still the overall best: no search of issue 16 (docs/results.md, Locomotion) found a
# gait that scores lower over 30 s (the best of them, CMA-ES seed 0 at 1250 evaluations,
# scores 12.65 at 0.252 m/s, 12.62 median over the 20 noisy starts below).
# 30 s episode: paper fitness 9.103 (f_s 8.357, f_t1 0.567, f_t2 0.924; the default gait
# scores 16.858), mean forward speed 0.281 m/s, 8.18 m in 30 s, 5.41 m in 20 s, no collision.
# Robustness (30 s each, no collision in any): ground friction 0.7 -> 0.289 m/s, fitness 8.91;
# friction 0.9 -> 0.280 m/s, 8.57; torso +10 % -> 0.272 m/s, 15.33; 5 start poses with 0.05 rad
# of noise per joint (seeds 1 to 5) -> 0.271 to 0.284 m/s, fitness 8.83 to 11.46; re-scored on
# 20 noisy start poses (seeds 1 to 20, never used in selection) -> 0.271 to 0.288 m/s (median
# 0.284), fitness 8.58 / 9.67 / 12.29 (min / median / max), no collision; the default gait
# easy4_cpg.yml there: 0.273 to 0.279 m/s, 15.14 / 18.48 / 19.45.
# Replay: bolero replay easy4_evolved.yml --video walk.mp4
nodes:
- id: 1
  type: SUBGRAPH
  name: phase
  subgraph_name: phase_generator.yml
  inputs:
  - {idx: 0, name: frequency, type: SUM, bias: 0.7349322853458882, default: 0.0}
  - {idx: 1, name: dt, type: SUM, bias: 0.01, default: 0.0}
  outputs:
  - {idx: 0, name: phase}
- id: 2
  type: SUBGRAPH
  name: fl_pulse
  subgraph_name: pulse.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: offset, type: SUM, bias: 0.008528829043459328, default: 0.0}
  - {idx: 2, name: duty, type: SUM, bias: 0.48824447987878017, default: 0.0}
  outputs:
  - {idx: 0, name: pulse}
  - {idx: 1, name: leg_phase}
  - {idx: 2, name: clipped_duty}
- id: 3
  type: SUBGRAPH
  name: fl_slope
  subgraph_name: slope.yml
  inputs:
  - {idx: 0, name: leg_phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: pulse, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 2, name: duty, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: local_phase}
- id: 4
  type: SUBGRAPH
  name: fr_pulse
  subgraph_name: pulse.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: offset, type: SUM, bias: 0.5141005904777791, default: 0.0}
  - {idx: 2, name: duty, type: SUM, bias: 0.4878749629234769, default: 0.0}
  outputs:
  - {idx: 0, name: pulse}
  - {idx: 1, name: leg_phase}
  - {idx: 2, name: clipped_duty}
- id: 5
  type: SUBGRAPH
  name: fr_slope
  subgraph_name: slope.yml
  inputs:
  - {idx: 0, name: leg_phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: pulse, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 2, name: duty, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: local_phase}
- id: 6
  type: SUBGRAPH
  name: rl_pulse
  subgraph_name: pulse.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: offset, type: SUM, bias: 0.5045781074100754, default: 0.0}
  - {idx: 2, name: duty, type: SUM, bias: 0.4946284473362406, default: 0.0}
  outputs:
  - {idx: 0, name: pulse}
  - {idx: 1, name: leg_phase}
  - {idx: 2, name: clipped_duty}
- id: 7
  type: SUBGRAPH
  name: rl_slope
  subgraph_name: slope.yml
  inputs:
  - {idx: 0, name: leg_phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: pulse, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 2, name: duty, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: local_phase}
- id: 8
  type: SUBGRAPH
  name: rr_pulse
  subgraph_name: pulse.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: offset, type: SUM, bias: 0.004035094755524037, default: 0.0}
  - {idx: 2, name: duty, type: SUM, bias: 0.5072523151610572, default: 0.0}
  outputs:
  - {idx: 0, name: pulse}
  - {idx: 1, name: leg_phase}
  - {idx: 2, name: clipped_duty}
- id: 9
  type: SUBGRAPH
  name: rr_slope
  subgraph_name: slope.yml
  inputs:
  - {idx: 0, name: leg_phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: pulse, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 2, name: duty, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: local_phase}
- id: 10
  type: SUBGRAPH
  name: fl_hip_yaw_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.009901218506397358, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.25486456362710364, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.09975237039383751, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.09875680644273141, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 11
  type: SUBGRAPH
  name: fl_hip_yaw_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.01398326681626294, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.7500428492579693, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.09815794724755064, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.1008320196426863, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 12
  type: SUBGRAPH
  name: fl_hip_roll_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.016968480731843427, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.23542053316093584, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.09733216583733456, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.10038442173448436, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 13
  type: SUBGRAPH
  name: fl_hip_roll_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.009642165812158154, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.7609518312955486, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.09926358401215313, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.09894802752416777, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 14
  type: SUBGRAPH
  name: fl_hip_pitch_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.26986333973640697, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.004483966232474097, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.12287538718830027, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.11906501902911104, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 15
  type: SUBGRAPH
  name: fl_hip_pitch_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.2617974471759448, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.5320367357339019, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.12786932083394043, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.13232671704183974, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 16
  type: SUBGRAPH
  name: fl_knee_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.2647012000364133, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.6923489895569288, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.12174859910524988, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.13205529292990245, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 17
  type: SUBGRAPH
  name: fl_knee_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.10650036250987815, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.3232470339605046, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.08580008507459266, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.08948118108457033, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 18
  type: SUBGRAPH
  name: fr_hip_yaw_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.0038254234056684933, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.24363198283978818, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.1008980103593574, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.09812633013122823, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 19
  type: SUBGRAPH
  name: fr_hip_yaw_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.021846194664434604, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.762526120847294, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.10421236614354465, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.10005374206850447, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 20
  type: SUBGRAPH
  name: fr_hip_roll_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.0016445670156819414, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.251591187180826, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.09985097475788515, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.10425105682325628, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 21
  type: SUBGRAPH
  name: fr_hip_roll_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.016121449750515326, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.7517217412070519, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.1013131523163531, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.09965684759491672, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 22
  type: SUBGRAPH
  name: fr_hip_pitch_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.2741142948098836, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.0029234418155666612, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.11944350704704347, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.12045350520303945, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 23
  type: SUBGRAPH
  name: fr_hip_pitch_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.24163440054697682, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.5272170193902826, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.1287395543331116, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.1286414720726013, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 24
  type: SUBGRAPH
  name: fr_knee_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.2671036842278065, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.682181522363297, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.13122749447418705, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.1288131904832194, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 25
  type: SUBGRAPH
  name: fr_knee_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.13726148509129654, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.345228876569948, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.08640006938965064, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.08623290014106016, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 26
  type: SUBGRAPH
  name: rl_hip_yaw_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.0045328639008856975, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.23885226352542605, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.10029848733960246, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.10156097342195605, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 27
  type: SUBGRAPH
  name: rl_hip_yaw_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.029411702938634487, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.7618256683514035, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.10328195283139738, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.09937697390598856, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 28
  type: SUBGRAPH
  name: rl_hip_roll_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.021418471237001135, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.2503954314617254, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.09915859205624618, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.09855163542084094, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 29
  type: SUBGRAPH
  name: rl_hip_roll_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.03791838050544993, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.7534510654743497, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.09884309882400986, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.10225479123072385, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 30
  type: SUBGRAPH
  name: rl_hip_pitch_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.21952707401425808, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.001010337099290486, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.10168887902540183, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.10163658654948522, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 31
  type: SUBGRAPH
  name: rl_hip_pitch_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.17038270898698826, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.5134417391975562, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.12158973295920807, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.12132900244842941, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 32
  type: SUBGRAPH
  name: rl_knee_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.31828431564203785, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.6242665988809657, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.12448282693931507, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.12679750470769466, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 33
  type: SUBGRAPH
  name: rl_knee_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.003744663870511311, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.37433310960859356, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.11277731335767288, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.11018621014382154, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 34
  type: SUBGRAPH
  name: rr_hip_yaw_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.004750864261110932, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.25835126038931594, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.09497084817046487, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.10326062296982023, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 35
  type: SUBGRAPH
  name: rr_hip_yaw_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.009320872120011758, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.7777881685649508, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.09880290933316054, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.09681060803684668, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 36
  type: SUBGRAPH
  name: rr_hip_roll_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.00934028101515505, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.23694674407782654, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.10043302640001302, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.09999738205826009, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 37
  type: SUBGRAPH
  name: rr_hip_roll_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.010371048607836553, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.7330568651387217, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.09888085147821954, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.10180322947239263, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 38
  type: SUBGRAPH
  name: rr_hip_pitch_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.2256133764037591, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.0022380870011310477, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.10030293236095209, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.10528981462141038, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 39
  type: SUBGRAPH
  name: rr_hip_pitch_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.16429702133167534, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.5287404994657031, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.12271047345198566, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.11939245830716916, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 40
  type: SUBGRAPH
  name: rr_knee_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.3466108677196491, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.6199081018715227, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.13037575195682208, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.12177769694703901, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 41
  type: SUBGRAPH
  name: rr_knee_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.06480641784414365, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.4168876019096644, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.10916652252574095, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.11445058995653148, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 42
  type: OUTPUT
  name: fl_hip_yaw
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.015136207713837946, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 43
  type: OUTPUT
  name: fl_hip_roll
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.07710295724710825, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 44
  type: OUTPUT
  name: fl_hip_pitch
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.4901445277159868, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 45
  type: OUTPUT
  name: fl_knee
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.7496070445875729, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 46
  type: OUTPUT
  name: fr_hip_yaw
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.019507972156717956, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 47
  type: OUTPUT
  name: fr_hip_roll
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.05371848634739784, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 48
  type: OUTPUT
  name: fr_hip_pitch
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.4529526398067354, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 49
  type: OUTPUT
  name: fr_knee
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.7321032779783723, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 50
  type: OUTPUT
  name: rl_hip_yaw
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.012011933401288033, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 51
  type: OUTPUT
  name: rl_hip_roll
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.11118134219614806, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 52
  type: OUTPUT
  name: rl_hip_pitch
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.030737138821786525, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 53
  type: OUTPUT
  name: rl_knee
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.3183989719642557, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 54
  type: OUTPUT
  name: rr_hip_yaw
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0013188630673246493, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 55
  type: OUTPUT
  name: rr_hip_roll
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.10338788785596575, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 56
  type: OUTPUT
  name: rr_hip_pitch
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.04602404760257772, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 57
  type: OUTPUT
  name: rr_knee
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.3170397137832488, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
edges:
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 2, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 2, fromNodeOutputIdx: 1, toNodeId: 3, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 2, fromNodeOutputIdx: 0, toNodeId: 3, toNodeInputIdx: 1, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 2, fromNodeOutputIdx: 2, toNodeId: 3, toNodeInputIdx: 2, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 4, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 4, fromNodeOutputIdx: 1, toNodeId: 5, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 4, fromNodeOutputIdx: 0, toNodeId: 5, toNodeInputIdx: 1, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 4, fromNodeOutputIdx: 2, toNodeId: 5, toNodeInputIdx: 2, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 6, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 6, fromNodeOutputIdx: 1, toNodeId: 7, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 6, fromNodeOutputIdx: 0, toNodeId: 7, toNodeInputIdx: 1, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 6, fromNodeOutputIdx: 2, toNodeId: 7, toNodeInputIdx: 2, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 8, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 8, fromNodeOutputIdx: 1, toNodeId: 9, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 8, fromNodeOutputIdx: 0, toNodeId: 9, toNodeInputIdx: 1, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 8, fromNodeOutputIdx: 2, toNodeId: 9, toNodeInputIdx: 2, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 3, fromNodeOutputIdx: 0, toNodeId: 10, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 3, fromNodeOutputIdx: 0, toNodeId: 11, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 3, fromNodeOutputIdx: 0, toNodeId: 12, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 3, fromNodeOutputIdx: 0, toNodeId: 13, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 3, fromNodeOutputIdx: 0, toNodeId: 14, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 3, fromNodeOutputIdx: 0, toNodeId: 15, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 3, fromNodeOutputIdx: 0, toNodeId: 16, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 3, fromNodeOutputIdx: 0, toNodeId: 17, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 5, fromNodeOutputIdx: 0, toNodeId: 18, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 5, fromNodeOutputIdx: 0, toNodeId: 19, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 5, fromNodeOutputIdx: 0, toNodeId: 20, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 5, fromNodeOutputIdx: 0, toNodeId: 21, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 5, fromNodeOutputIdx: 0, toNodeId: 22, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 5, fromNodeOutputIdx: 0, toNodeId: 23, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 5, fromNodeOutputIdx: 0, toNodeId: 24, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 5, fromNodeOutputIdx: 0, toNodeId: 25, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 7, fromNodeOutputIdx: 0, toNodeId: 26, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 7, fromNodeOutputIdx: 0, toNodeId: 27, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 7, fromNodeOutputIdx: 0, toNodeId: 28, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 7, fromNodeOutputIdx: 0, toNodeId: 29, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 7, fromNodeOutputIdx: 0, toNodeId: 30, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 7, fromNodeOutputIdx: 0, toNodeId: 31, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 7, fromNodeOutputIdx: 0, toNodeId: 32, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 7, fromNodeOutputIdx: 0, toNodeId: 33, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 9, fromNodeOutputIdx: 0, toNodeId: 34, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 9, fromNodeOutputIdx: 0, toNodeId: 35, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 9, fromNodeOutputIdx: 0, toNodeId: 36, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 9, fromNodeOutputIdx: 0, toNodeId: 37, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 9, fromNodeOutputIdx: 0, toNodeId: 38, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 9, fromNodeOutputIdx: 0, toNodeId: 39, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 9, fromNodeOutputIdx: 0, toNodeId: 40, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 9, fromNodeOutputIdx: 0, toNodeId: 41, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 10, fromNodeOutputIdx: 0, toNodeId: 42, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 11, fromNodeOutputIdx: 0, toNodeId: 42, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 12, fromNodeOutputIdx: 0, toNodeId: 43, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 13, fromNodeOutputIdx: 0, toNodeId: 43, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 14, fromNodeOutputIdx: 0, toNodeId: 44, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 15, fromNodeOutputIdx: 0, toNodeId: 44, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 16, fromNodeOutputIdx: 0, toNodeId: 45, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 17, fromNodeOutputIdx: 0, toNodeId: 45, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 18, fromNodeOutputIdx: 0, toNodeId: 46, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 19, fromNodeOutputIdx: 0, toNodeId: 46, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 20, fromNodeOutputIdx: 0, toNodeId: 47, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 21, fromNodeOutputIdx: 0, toNodeId: 47, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 22, fromNodeOutputIdx: 0, toNodeId: 48, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 23, fromNodeOutputIdx: 0, toNodeId: 48, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 24, fromNodeOutputIdx: 0, toNodeId: 49, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 25, fromNodeOutputIdx: 0, toNodeId: 49, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 26, fromNodeOutputIdx: 0, toNodeId: 50, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 27, fromNodeOutputIdx: 0, toNodeId: 50, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 28, fromNodeOutputIdx: 0, toNodeId: 51, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 29, fromNodeOutputIdx: 0, toNodeId: 51, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 30, fromNodeOutputIdx: 0, toNodeId: 52, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 31, fromNodeOutputIdx: 0, toNodeId: 52, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 32, fromNodeOutputIdx: 0, toNodeId: 53, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 33, fromNodeOutputIdx: 0, toNodeId: 53, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 34, fromNodeOutputIdx: 0, toNodeId: 54, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 35, fromNodeOutputIdx: 0, toNodeId: 54, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 36, fromNodeOutputIdx: 0, toNodeId: 55, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 37, fromNodeOutputIdx: 0, toNodeId: 55, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 38, fromNodeOutputIdx: 0, toNodeId: 56, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 39, fromNodeOutputIdx: 0, toNodeId: 56, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 40, fromNodeOutputIdx: 0, toNodeId: 57, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 41, fromNodeOutputIdx: 0, toNodeId: 57, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
parameters:
  phase.frequency.bias: {lower: 0.2, upper: 3.0, description: "global phase: gait frequency (Hz)"}
  fl_pulse.offset.bias: {lower: 0.0, upper: 1.0, description: "leg fl: phase offset of a leg against the global phase (cycles)"}
  fl_pulse.duty.bias: {lower: 0.05, upper: 0.95, description: "leg fl: fraction of the cycle the leg's pulse is on (fraction)"}
  fr_pulse.offset.bias: {lower: 0.0, upper: 1.0, description: "leg fr: phase offset of a leg against the global phase (cycles)"}
  fr_pulse.duty.bias: {lower: 0.05, upper: 0.95, description: "leg fr: fraction of the cycle the leg's pulse is on (fraction)"}
  rl_pulse.offset.bias: {lower: 0.0, upper: 1.0, description: "leg rl: phase offset of a leg against the global phase (cycles)"}
  rl_pulse.duty.bias: {lower: 0.05, upper: 0.95, description: "leg rl: fraction of the cycle the leg's pulse is on (fraction)"}
  rr_pulse.offset.bias: {lower: 0.0, upper: 1.0, description: "leg rr: phase offset of a leg against the global phase (cycles)"}
  rr_pulse.duty.bias: {lower: 0.05, upper: 0.95, description: "leg rr: fraction of the cycle the leg's pulse is on (fraction)"}
  fl_hip_yaw_k1.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 1 of fl_hip_yaw: peak value of a Gaussian kernel (rad)"}
  fl_hip_yaw_k1.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 1 of fl_hip_yaw: local phase at which a kernel peaks (cycles)"}
  fl_hip_yaw_k1.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of fl_hip_yaw: standard deviation before the kernel's centre (cycles)"}
  fl_hip_yaw_k1.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of fl_hip_yaw: standard deviation after the kernel's centre (cycles)"}
  fl_hip_yaw_k2.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 2 of fl_hip_yaw: peak value of a Gaussian kernel (rad)"}
  fl_hip_yaw_k2.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 2 of fl_hip_yaw: local phase at which a kernel peaks (cycles)"}
  fl_hip_yaw_k2.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of fl_hip_yaw: standard deviation before the kernel's centre (cycles)"}
  fl_hip_yaw_k2.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of fl_hip_yaw: standard deviation after the kernel's centre (cycles)"}
  fl_hip_roll_k1.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 1 of fl_hip_roll: peak value of a Gaussian kernel (rad)"}
  fl_hip_roll_k1.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 1 of fl_hip_roll: local phase at which a kernel peaks (cycles)"}
  fl_hip_roll_k1.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of fl_hip_roll: standard deviation before the kernel's centre (cycles)"}
  fl_hip_roll_k1.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of fl_hip_roll: standard deviation after the kernel's centre (cycles)"}
  fl_hip_roll_k2.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 2 of fl_hip_roll: peak value of a Gaussian kernel (rad)"}
  fl_hip_roll_k2.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 2 of fl_hip_roll: local phase at which a kernel peaks (cycles)"}
  fl_hip_roll_k2.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of fl_hip_roll: standard deviation before the kernel's centre (cycles)"}
  fl_hip_roll_k2.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of fl_hip_roll: standard deviation after the kernel's centre (cycles)"}
  fl_hip_pitch_k1.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 1 of fl_hip_pitch: peak value of a Gaussian kernel (rad)"}
  fl_hip_pitch_k1.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 1 of fl_hip_pitch: local phase at which a kernel peaks (cycles)"}
  fl_hip_pitch_k1.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of fl_hip_pitch: standard deviation before the kernel's centre (cycles)"}
  fl_hip_pitch_k1.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of fl_hip_pitch: standard deviation after the kernel's centre (cycles)"}
  fl_hip_pitch_k2.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 2 of fl_hip_pitch: peak value of a Gaussian kernel (rad)"}
  fl_hip_pitch_k2.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 2 of fl_hip_pitch: local phase at which a kernel peaks (cycles)"}
  fl_hip_pitch_k2.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of fl_hip_pitch: standard deviation before the kernel's centre (cycles)"}
  fl_hip_pitch_k2.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of fl_hip_pitch: standard deviation after the kernel's centre (cycles)"}
  fl_knee_k1.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 1 of fl_knee: peak value of a Gaussian kernel (rad)"}
  fl_knee_k1.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 1 of fl_knee: local phase at which a kernel peaks (cycles)"}
  fl_knee_k1.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of fl_knee: standard deviation before the kernel's centre (cycles)"}
  fl_knee_k1.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of fl_knee: standard deviation after the kernel's centre (cycles)"}
  fl_knee_k2.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 2 of fl_knee: peak value of a Gaussian kernel (rad)"}
  fl_knee_k2.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 2 of fl_knee: local phase at which a kernel peaks (cycles)"}
  fl_knee_k2.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of fl_knee: standard deviation before the kernel's centre (cycles)"}
  fl_knee_k2.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of fl_knee: standard deviation after the kernel's centre (cycles)"}
  fr_hip_yaw_k1.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 1 of fr_hip_yaw: peak value of a Gaussian kernel (rad)"}
  fr_hip_yaw_k1.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 1 of fr_hip_yaw: local phase at which a kernel peaks (cycles)"}
  fr_hip_yaw_k1.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of fr_hip_yaw: standard deviation before the kernel's centre (cycles)"}
  fr_hip_yaw_k1.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of fr_hip_yaw: standard deviation after the kernel's centre (cycles)"}
  fr_hip_yaw_k2.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 2 of fr_hip_yaw: peak value of a Gaussian kernel (rad)"}
  fr_hip_yaw_k2.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 2 of fr_hip_yaw: local phase at which a kernel peaks (cycles)"}
  fr_hip_yaw_k2.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of fr_hip_yaw: standard deviation before the kernel's centre (cycles)"}
  fr_hip_yaw_k2.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of fr_hip_yaw: standard deviation after the kernel's centre (cycles)"}
  fr_hip_roll_k1.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 1 of fr_hip_roll: peak value of a Gaussian kernel (rad)"}
  fr_hip_roll_k1.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 1 of fr_hip_roll: local phase at which a kernel peaks (cycles)"}
  fr_hip_roll_k1.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of fr_hip_roll: standard deviation before the kernel's centre (cycles)"}
  fr_hip_roll_k1.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of fr_hip_roll: standard deviation after the kernel's centre (cycles)"}
  fr_hip_roll_k2.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 2 of fr_hip_roll: peak value of a Gaussian kernel (rad)"}
  fr_hip_roll_k2.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 2 of fr_hip_roll: local phase at which a kernel peaks (cycles)"}
  fr_hip_roll_k2.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of fr_hip_roll: standard deviation before the kernel's centre (cycles)"}
  fr_hip_roll_k2.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of fr_hip_roll: standard deviation after the kernel's centre (cycles)"}
  fr_hip_pitch_k1.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 1 of fr_hip_pitch: peak value of a Gaussian kernel (rad)"}
  fr_hip_pitch_k1.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 1 of fr_hip_pitch: local phase at which a kernel peaks (cycles)"}
  fr_hip_pitch_k1.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of fr_hip_pitch: standard deviation before the kernel's centre (cycles)"}
  fr_hip_pitch_k1.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of fr_hip_pitch: standard deviation after the kernel's centre (cycles)"}
  fr_hip_pitch_k2.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 2 of fr_hip_pitch: peak value of a Gaussian kernel (rad)"}
  fr_hip_pitch_k2.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 2 of fr_hip_pitch: local phase at which a kernel peaks (cycles)"}
  fr_hip_pitch_k2.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of fr_hip_pitch: standard deviation before the kernel's centre (cycles)"}
  fr_hip_pitch_k2.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of fr_hip_pitch: standard deviation after the kernel's centre (cycles)"}
  fr_knee_k1.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 1 of fr_knee: peak value of a Gaussian kernel (rad)"}
  fr_knee_k1.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 1 of fr_knee: local phase at which a kernel peaks (cycles)"}
  fr_knee_k1.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of fr_knee: standard deviation before the kernel's centre (cycles)"}
  fr_knee_k1.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of fr_knee: standard deviation after the kernel's centre (cycles)"}
  fr_knee_k2.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 2 of fr_knee: peak value of a Gaussian kernel (rad)"}
  fr_knee_k2.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 2 of fr_knee: local phase at which a kernel peaks (cycles)"}
  fr_knee_k2.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of fr_knee: standard deviation before the kernel's centre (cycles)"}
  fr_knee_k2.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of fr_knee: standard deviation after the kernel's centre (cycles)"}
  rl_hip_yaw_k1.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 1 of rl_hip_yaw: peak value of a Gaussian kernel (rad)"}
  rl_hip_yaw_k1.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 1 of rl_hip_yaw: local phase at which a kernel peaks (cycles)"}
  rl_hip_yaw_k1.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of rl_hip_yaw: standard deviation before the kernel's centre (cycles)"}
  rl_hip_yaw_k1.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of rl_hip_yaw: standard deviation after the kernel's centre (cycles)"}
  rl_hip_yaw_k2.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 2 of rl_hip_yaw: peak value of a Gaussian kernel (rad)"}
  rl_hip_yaw_k2.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 2 of rl_hip_yaw: local phase at which a kernel peaks (cycles)"}
  rl_hip_yaw_k2.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of rl_hip_yaw: standard deviation before the kernel's centre (cycles)"}
  rl_hip_yaw_k2.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of rl_hip_yaw: standard deviation after the kernel's centre (cycles)"}
  rl_hip_roll_k1.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 1 of rl_hip_roll: peak value of a Gaussian kernel (rad)"}
  rl_hip_roll_k1.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 1 of rl_hip_roll: local phase at which a kernel peaks (cycles)"}
  rl_hip_roll_k1.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of rl_hip_roll: standard deviation before the kernel's centre (cycles)"}
  rl_hip_roll_k1.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of rl_hip_roll: standard deviation after the kernel's centre (cycles)"}
  rl_hip_roll_k2.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 2 of rl_hip_roll: peak value of a Gaussian kernel (rad)"}
  rl_hip_roll_k2.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 2 of rl_hip_roll: local phase at which a kernel peaks (cycles)"}
  rl_hip_roll_k2.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of rl_hip_roll: standard deviation before the kernel's centre (cycles)"}
  rl_hip_roll_k2.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of rl_hip_roll: standard deviation after the kernel's centre (cycles)"}
  rl_hip_pitch_k1.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 1 of rl_hip_pitch: peak value of a Gaussian kernel (rad)"}
  rl_hip_pitch_k1.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 1 of rl_hip_pitch: local phase at which a kernel peaks (cycles)"}
  rl_hip_pitch_k1.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of rl_hip_pitch: standard deviation before the kernel's centre (cycles)"}
  rl_hip_pitch_k1.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of rl_hip_pitch: standard deviation after the kernel's centre (cycles)"}
  rl_hip_pitch_k2.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 2 of rl_hip_pitch: peak value of a Gaussian kernel (rad)"}
  rl_hip_pitch_k2.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 2 of rl_hip_pitch: local phase at which a kernel peaks (cycles)"}
  rl_hip_pitch_k2.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of rl_hip_pitch: standard deviation before the kernel's centre (cycles)"}
  rl_hip_pitch_k2.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of rl_hip_pitch: standard deviation after the kernel's centre (cycles)"}
  rl_knee_k1.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 1 of rl_knee: peak value of a Gaussian kernel (rad)"}
  rl_knee_k1.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 1 of rl_knee: local phase at which a kernel peaks (cycles)"}
  rl_knee_k1.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of rl_knee: standard deviation before the kernel's centre (cycles)"}
  rl_knee_k1.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of rl_knee: standard deviation after the kernel's centre (cycles)"}
  rl_knee_k2.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 2 of rl_knee: peak value of a Gaussian kernel (rad)"}
  rl_knee_k2.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 2 of rl_knee: local phase at which a kernel peaks (cycles)"}
  rl_knee_k2.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of rl_knee: standard deviation before the kernel's centre (cycles)"}
  rl_knee_k2.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of rl_knee: standard deviation after the kernel's centre (cycles)"}
  rr_hip_yaw_k1.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 1 of rr_hip_yaw: peak value of a Gaussian kernel (rad)"}
  rr_hip_yaw_k1.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 1 of rr_hip_yaw: local phase at which a kernel peaks (cycles)"}
  rr_hip_yaw_k1.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of rr_hip_yaw: standard deviation before the kernel's centre (cycles)"}
  rr_hip_yaw_k1.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of rr_hip_yaw: standard deviation after the kernel's centre (cycles)"}
  rr_hip_yaw_k2.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 2 of rr_hip_yaw: peak value of a Gaussian kernel (rad)"}
  rr_hip_yaw_k2.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 2 of rr_hip_yaw: local phase at which a kernel peaks (cycles)"}
  rr_hip_yaw_k2.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of rr_hip_yaw: standard deviation before the kernel's centre (cycles)"}
  rr_hip_yaw_k2.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of rr_hip_yaw: standard deviation after the kernel's centre (cycles)"}
  rr_hip_roll_k1.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 1 of rr_hip_roll: peak value of a Gaussian kernel (rad)"}
  rr_hip_roll_k1.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 1 of rr_hip_roll: local phase at which a kernel peaks (cycles)"}
  rr_hip_roll_k1.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of rr_hip_roll: standard deviation before the kernel's centre (cycles)"}
  rr_hip_roll_k1.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of rr_hip_roll: standard deviation after the kernel's centre (cycles)"}
  rr_hip_roll_k2.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 2 of rr_hip_roll: peak value of a Gaussian kernel (rad)"}
  rr_hip_roll_k2.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 2 of rr_hip_roll: local phase at which a kernel peaks (cycles)"}
  rr_hip_roll_k2.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of rr_hip_roll: standard deviation before the kernel's centre (cycles)"}
  rr_hip_roll_k2.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of rr_hip_roll: standard deviation after the kernel's centre (cycles)"}
  rr_hip_pitch_k1.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 1 of rr_hip_pitch: peak value of a Gaussian kernel (rad)"}
  rr_hip_pitch_k1.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 1 of rr_hip_pitch: local phase at which a kernel peaks (cycles)"}
  rr_hip_pitch_k1.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of rr_hip_pitch: standard deviation before the kernel's centre (cycles)"}
  rr_hip_pitch_k1.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of rr_hip_pitch: standard deviation after the kernel's centre (cycles)"}
  rr_hip_pitch_k2.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 2 of rr_hip_pitch: peak value of a Gaussian kernel (rad)"}
  rr_hip_pitch_k2.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 2 of rr_hip_pitch: local phase at which a kernel peaks (cycles)"}
  rr_hip_pitch_k2.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of rr_hip_pitch: standard deviation before the kernel's centre (cycles)"}
  rr_hip_pitch_k2.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of rr_hip_pitch: standard deviation after the kernel's centre (cycles)"}
  rr_knee_k1.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 1 of rr_knee: peak value of a Gaussian kernel (rad)"}
  rr_knee_k1.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 1 of rr_knee: local phase at which a kernel peaks (cycles)"}
  rr_knee_k1.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of rr_knee: standard deviation before the kernel's centre (cycles)"}
  rr_knee_k1.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 1 of rr_knee: standard deviation after the kernel's centre (cycles)"}
  rr_knee_k2.amplitude.bias: {lower: -1.0, upper: 1.0, description: "kernel 2 of rr_knee: peak value of a Gaussian kernel (rad)"}
  rr_knee_k2.center.bias: {lower: 0.0, upper: 1.0, description: "kernel 2 of rr_knee: local phase at which a kernel peaks (cycles)"}
  rr_knee_k2.width_left.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of rr_knee: standard deviation before the kernel's centre (cycles)"}
  rr_knee_k2.width_right.bias: {lower: 0.02, upper: 0.25, description: "kernel 2 of rr_knee: standard deviation after the kernel's centre (cycles)"}
  fl_hip_yaw.in1.bias: {lower: -1.5707963267948966, upper: 1.5707963267948966, description: "joint fl_hip_yaw: constant term of a joint pattern (rad)"}
  fl_hip_roll.in1.bias: {lower: -1.5707963267948966, upper: 1.5707963267948966, description: "joint fl_hip_roll: constant term of a joint pattern (rad)"}
  fl_hip_pitch.in1.bias: {lower: -1.5707963267948966, upper: 1.5707963267948966, description: "joint fl_hip_pitch: constant term of a joint pattern (rad)"}
  fl_knee.in1.bias: {lower: -1.5707963267948966, upper: 1.5707963267948966, description: "joint fl_knee: constant term of a joint pattern (rad)"}
  fr_hip_yaw.in1.bias: {lower: -1.5707963267948966, upper: 1.5707963267948966, description: "joint fr_hip_yaw: constant term of a joint pattern (rad)"}
  fr_hip_roll.in1.bias: {lower: -1.5707963267948966, upper: 1.5707963267948966, description: "joint fr_hip_roll: constant term of a joint pattern (rad)"}
  fr_hip_pitch.in1.bias: {lower: -1.5707963267948966, upper: 1.5707963267948966, description: "joint fr_hip_pitch: constant term of a joint pattern (rad)"}
  fr_knee.in1.bias: {lower: -1.5707963267948966, upper: 1.5707963267948966, description: "joint fr_knee: constant term of a joint pattern (rad)"}
  rl_hip_yaw.in1.bias: {lower: -1.5707963267948966, upper: 1.5707963267948966, description: "joint rl_hip_yaw: constant term of a joint pattern (rad)"}
  rl_hip_roll.in1.bias: {lower: -1.5707963267948966, upper: 1.5707963267948966, description: "joint rl_hip_roll: constant term of a joint pattern (rad)"}
  rl_hip_pitch.in1.bias: {lower: -1.5707963267948966, upper: 1.5707963267948966, description: "joint rl_hip_pitch: constant term of a joint pattern (rad)"}
  rl_knee.in1.bias: {lower: -1.5707963267948966, upper: 1.5707963267948966, description: "joint rl_knee: constant term of a joint pattern (rad)"}
  rr_hip_yaw.in1.bias: {lower: -1.5707963267948966, upper: 1.5707963267948966, description: "joint rr_hip_yaw: constant term of a joint pattern (rad)"}
  rr_hip_roll.in1.bias: {lower: -1.5707963267948966, upper: 1.5707963267948966, description: "joint rr_hip_roll: constant term of a joint pattern (rad)"}
  rr_hip_pitch.in1.bias: {lower: -1.5707963267948966, upper: 1.5707963267948966, description: "joint rr_hip_pitch: constant term of a joint pattern (rad)"}
  rr_knee.in1.bias: {lower: -1.5707963267948966, upper: 1.5707963267948966, description: "joint rr_knee: constant term of a joint pattern (rad)"}
descriptions:
  controller: CPG of DESIGN.md section 4 (docs/cpg.md)
  legs:
    fl:
    - fl_hip_yaw
    - fl_hip_roll
    - fl_hip_pitch
    - fl_knee
    fr:
    - fr_hip_yaw
    - fr_hip_roll
    - fr_hip_pitch
    - fr_knee
    rl:
    - rl_hip_yaw
    - rl_hip_roll
    - rl_hip_pitch
    - rl_knee
    rr:
    - rr_hip_yaw
    - rr_hip_roll
    - rr_hip_pitch
    - rr_knee
