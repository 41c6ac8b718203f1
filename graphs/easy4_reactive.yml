# Reactive (closed-loop) EASY4 trot (issue 17): graphs/easy4_evolved.yml with two feedback loops,
# each one sensor gene per leg (sabre.sensor_genes.add_sensor_gene: observation -> PIPE gain node
# with a self-loop low-pass -> the joint's offset port):
# - heading: yaw (rad) into the hip-yaw offsets, about -0.8 (front left), +0.8 (front right),
#   +0.8 (rear left), -0.8 (rear right) rad per rad: turned left, the front feet point right and
#   the rear feet left, steering back as a car's wheels would;
# - balance: roll (rad) into the hip-roll offsets, about -0.8 (left legs) and +0.8 (right legs)
#   rad per rad: rolled to the right (left side up), every leg swings to the right, under the
#   falling side.
# Made in two steps: the gains and signs chosen by hand on a small grid (seeds 0-2, 10-13 and
# 100-105 of 15 to 30 s episodes), then all 177 declared parameters (pattern and feedback) tuned
# with SABRE's noise-aware search (search: cma_niches, fixed structure, sigma_init 0.004,
# population 12, 2 episodes per evaluation with 0.05 rad of start-pose noise, Fitness: straight,
# 20 s episodes with 2 N s pushes; run seed 7, 273 evaluations, the incumbent after generation 20).
# Figures below measured under mujoco 4.1.0 (2026-12-17; bolero eval easy4_reactive.yml
# --fitness straight; seeds 200-209 and 300-302 were never used in selection).
# 30 s episode: paper fitness 20.277 (f_s 19.583, f_t1 0.525, f_t2 0.863; easy4_evolved.yml
# scores 9.103), mean forward speed 0.269 m/s, 7.85 m in 30 s, no collision; heading change
# +0.002 rad, lateral deviation +0.051 m (easy4_evolved.yml: +0.035 rad, -0.42 m); straight
# fitness 20.807 (easy4_evolved.yml 13.657).
# Noisy starts (0.05 rad per joint, seeds 200-209, flat, 30 s): 0.268 to 0.270 m/s, |heading|
# at most 0.009 rad, |lateral| at most 0.14 m (easy4_evolved.yml: up to 0.36 rad and 1.90 m);
# with 5 pushes of 1.0 N s as well: 0.262 to 0.266 m/s, at most 0.010 rad and 0.16 m.
# Rough ground (2 cm, TerrainSeed 0-4, 30 s): 0.258 to 0.263 m/s, |heading| at most 0.012 rad,
# |lateral| at most 0.11 m, no fall (easy4_evolved.yml: up to 0.31 rad and 1.00 m).
# Push survival (locomotion_env.robustness.push_survival, 30 s, 5 pushes of 100 ms, seeds 0-9,
# 9 of 10 standing): flat 3.0 N s (3.25: 7 of 10; easy4_evolved.yml 1.0, easy4_cpg.yml 1.25),
# rough 2 cm 3.25 N s (3.5: 3 of 10; easy4_evolved.yml 1.0, easy4_cpg.yml 1.25).
# Replay: bolero replay easy4_reactive.yml --scene rough --push 2 --video reactive.mp4
nodes:
- id: 1
  type: SUBGRAPH
  name: phase
  subgraph_name: phase_generator.yml
  inputs:
  - {idx: 0, name: frequency, type: SUM, bias: 0.7033137916108645, default: 0.0}
  - {idx: 1, name: dt, type: SUM, bias: 0.01, default: 0.0}
  outputs:
  - {idx: 0, name: phase}
- id: 2
  type: SUBGRAPH
  name: fl_pulse
  subgraph_name: pulse.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: offset, type: SUM, bias: 0.006877580990221333, default: 0.0}
  - {idx: 2, name: duty, type: SUM, bias: 0.4904370130155117, default: 0.0}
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
  - {idx: 1, name: offset, type: SUM, bias: 0.5133011375640636, default: 0.0}
  - {idx: 2, name: duty, type: SUM, bias: 0.4878153348349565, default: 0.0}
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
  - {idx: 1, name: offset, type: SUM, bias: 0.502187293485724, default: 0.0}
  - {idx: 2, name: duty, type: SUM, bias: 0.5083930638904037, default: 0.0}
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
  - {idx: 1, name: offset, type: SUM, bias: 0.004348326038730507, default: 0.0}
  - {idx: 2, name: duty, type: SUM, bias: 0.508712984865696, default: 0.0}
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
  - {idx: 1, name: amplitude, type: SUM, bias: 0.03052090728739376, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.24679866648488868, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.10077196185664011, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.09925938143302955, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 11
  type: SUBGRAPH
  name: fl_hip_yaw_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.037730877116407324, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.7433659747297838, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.0954916951699626, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.10370271054247243, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 12
  type: SUBGRAPH
  name: fl_hip_roll_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.015104100460368253, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.23309062801326447, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.09823938683215745, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.09833956314911889, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 13
  type: SUBGRAPH
  name: fl_hip_roll_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.0033045240167246526, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.776840417483859, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.09581673680321998, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.09799930442081375, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 14
  type: SUBGRAPH
  name: fl_hip_pitch_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.25032351276391007, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.0022639196496108734, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.12075004668403784, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.11690902921694336, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 15
  type: SUBGRAPH
  name: fl_hip_pitch_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.2575503993628715, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.5380596933235718, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.1275598830400793, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.13280891083566046, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 16
  type: SUBGRAPH
  name: fl_knee_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.2716044963096811, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.6885421169616742, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.12115932042871978, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.13438633723001864, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 17
  type: SUBGRAPH
  name: fl_knee_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.09803532116145142, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.3190416668106041, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.08494281679183384, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.08905428036929204, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 18
  type: SUBGRAPH
  name: fr_hip_yaw_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.015790258567517257, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.24825130832960976, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.10110910388767429, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.0960188759554009, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 19
  type: SUBGRAPH
  name: fr_hip_yaw_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.00969335987265696, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.7675978682093723, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.10504354367129203, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.0995499351449702, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 20
  type: SUBGRAPH
  name: fr_hip_roll_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.011229438647239909, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.2535902490201247, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.0980162702356063, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.10497162717752849, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 21
  type: SUBGRAPH
  name: fr_hip_roll_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.011809721426471409, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.7574940518078003, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.09691328475414383, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.1005315070943956, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 22
  type: SUBGRAPH
  name: fr_hip_pitch_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.3152721527092648, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.0015949859218026342, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.11891322480548716, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.12160640460145816, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 23
  type: SUBGRAPH
  name: fr_hip_pitch_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.21548245438607305, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.5287408364955671, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.1288732908890516, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.12983721592205535, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 24
  type: SUBGRAPH
  name: fr_knee_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.27789125628381783, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.6884865576558793, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.12998351430632632, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.12777404349953905, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 25
  type: SUBGRAPH
  name: fr_knee_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.1513912535995392, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.3529551009350493, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.08666395779452415, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.08626799365626432, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 26
  type: SUBGRAPH
  name: rl_hip_yaw_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.0019401841098364292, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.23652662012283973, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.09835934000982438, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.09843492846192572, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 27
  type: SUBGRAPH
  name: rl_hip_yaw_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.031523356550619885, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.7570817190755286, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.10406600611975964, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.0998603111958424, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 28
  type: SUBGRAPH
  name: rl_hip_roll_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.004765807378592335, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.2377825339427118, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.10215732185407284, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.09755910741533788, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 29
  type: SUBGRAPH
  name: rl_hip_roll_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.037848498326837454, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.764868804236366, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.09800925473459611, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.10357337423687815, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 30
  type: SUBGRAPH
  name: rl_hip_pitch_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.20163318441622713, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.0032778700309571184, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.10178977964605603, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.10230487175316749, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 31
  type: SUBGRAPH
  name: rl_hip_pitch_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.15861913761603408, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.5259039812771413, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.12419962529043904, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.11872813657043586, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 32
  type: SUBGRAPH
  name: rl_knee_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.3486491686441646, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.6315952049460032, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.12580500657327615, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.12702913814497824, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 33
  type: SUBGRAPH
  name: rl_knee_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.00027063786766778897, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.36616978230851505, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.11304857688612861, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.10767583591324656, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 34
  type: SUBGRAPH
  name: rr_hip_yaw_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.006706034585711618, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.26611582728415356, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.09480132029930871, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.10241952537425343, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 35
  type: SUBGRAPH
  name: rr_hip_yaw_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.04255615030644222, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.777329212970187, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.09885346033176613, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.09712928988010862, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 36
  type: SUBGRAPH
  name: rr_hip_roll_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.01962358673231457, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.2329351423525552, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.10066185869005015, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.09918393465113172, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 37
  type: SUBGRAPH
  name: rr_hip_roll_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.016738358836664302, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.7295536255834192, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.10035042012592608, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.10318328618524852, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 38
  type: SUBGRAPH
  name: rr_hip_pitch_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.22291669463867403, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.0028763119073955653, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.10183981202221243, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.10420640781596803, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 39
  type: SUBGRAPH
  name: rr_hip_pitch_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: -0.170846559183766, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.5251485688606681, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.12462915396463857, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.11954489452172704, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 40
  type: SUBGRAPH
  name: rr_knee_k1
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.33184392209984814, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.624481244154011, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.13135087431925413, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.12257896418931508, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 41
  type: SUBGRAPH
  name: rr_knee_k2
  subgraph_name: gaussian_kernel.yml
  inputs:
  - {idx: 0, name: phase, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: amplitude, type: SUM, bias: 0.04267580828550388, default: 0.0}
  - {idx: 2, name: center, type: SUM, bias: 0.4309077631706142, default: 0.0}
  - {idx: 3, name: width_left, type: SUM, bias: 0.10965004729671209, default: 0.0}
  - {idx: 4, name: width_right, type: SUM, bias: 0.11743110199095837, default: 0.0}
  outputs:
  - {idx: 0, name: value}
- id: 42
  type: OUTPUT
  name: fl_hip_yaw
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.029240511191358287, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 43
  type: OUTPUT
  name: fl_hip_roll
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.0640909119205968, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 44
  type: OUTPUT
  name: fl_hip_pitch
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.4783580693237073, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 45
  type: OUTPUT
  name: fl_knee
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.7695052087789809, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 46
  type: OUTPUT
  name: fr_hip_yaw
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.03789047309858229, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 47
  type: OUTPUT
  name: fr_hip_roll
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.015264084110260256, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 48
  type: OUTPUT
  name: fr_hip_pitch
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.45926379698555486, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 49
  type: OUTPUT
  name: fr_knee
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.6964087705806272, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 50
  type: OUTPUT
  name: rl_hip_yaw
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.00540590874004554, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 51
  type: OUTPUT
  name: rl_hip_roll
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.13678900225186252, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 52
  type: OUTPUT
  name: rl_hip_pitch
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.06704105446055908, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 53
  type: OUTPUT
  name: rl_knee
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.3589600701416973, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 54
  type: OUTPUT
  name: rr_hip_yaw
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.005743213204892683, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 55
  type: OUTPUT
  name: rr_hip_roll
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.10553703088842492, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 56
  type: OUTPUT
  name: rr_hip_pitch
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.03729196849032257, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 57
  type: OUTPUT
  name: rr_knee
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.28169681103831645, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 58
  type: INPUT
  name: yaw
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 59
  type: PIPE
  name: sensor_1000_gain
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0010261373121826511, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 60
  type: PIPE
  name: sensor_1001_gain
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.0006181241912710522, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 61
  type: PIPE
  name: sensor_1002_gain
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.004689969941464034, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 62
  type: PIPE
  name: sensor_1003_gain
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.004359528702917365, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 63
  type: INPUT
  name: roll
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 64
  type: PIPE
  name: sensor_1004_gain
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0009373912661866657, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 65
  type: PIPE
  name: sensor_1005_gain
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.0010439309192282198, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 66
  type: PIPE
  name: sensor_1006_gain
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.006068762360838337, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 67
  type: PIPE
  name: sensor_1007_gain
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0028135768127577343, default: 0.0}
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
- {fromNodeId: 58, fromNodeOutputIdx: 0, toNodeId: 59, toNodeInputIdx: 0, weight: -0.8257427855484365, ignore_for_sort: 0}
- {fromNodeId: 59, fromNodeOutputIdx: 0, toNodeId: 59, toNodeInputIdx: 0, weight: 0.0012450991208008337, ignore_for_sort: 0}
- {fromNodeId: 59, fromNodeOutputIdx: 0, toNodeId: 42, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 58, fromNodeOutputIdx: 0, toNodeId: 60, toNodeInputIdx: 0, weight: 0.7899347794610072, ignore_for_sort: 0}
- {fromNodeId: 60, fromNodeOutputIdx: 0, toNodeId: 60, toNodeInputIdx: 0, weight: 0.0005100919172904256, ignore_for_sort: 0}
- {fromNodeId: 60, fromNodeOutputIdx: 0, toNodeId: 46, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 58, fromNodeOutputIdx: 0, toNodeId: 61, toNodeInputIdx: 0, weight: 0.779662813720718, ignore_for_sort: 0}
- {fromNodeId: 61, fromNodeOutputIdx: 0, toNodeId: 61, toNodeInputIdx: 0, weight: 0.0002686072944331811, ignore_for_sort: 0}
- {fromNodeId: 61, fromNodeOutputIdx: 0, toNodeId: 50, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 58, fromNodeOutputIdx: 0, toNodeId: 62, toNodeInputIdx: 0, weight: -0.8181878785845177, ignore_for_sort: 0}
- {fromNodeId: 62, fromNodeOutputIdx: 0, toNodeId: 62, toNodeInputIdx: 0, weight: 0.0003494767922822214, ignore_for_sort: 0}
- {fromNodeId: 62, fromNodeOutputIdx: 0, toNodeId: 54, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 63, fromNodeOutputIdx: 0, toNodeId: 64, toNodeInputIdx: 0, weight: -0.7751958888480311, ignore_for_sort: 0}
- {fromNodeId: 64, fromNodeOutputIdx: 0, toNodeId: 64, toNodeInputIdx: 0, weight: 5.232162170222923e-06, ignore_for_sort: 0}
- {fromNodeId: 64, fromNodeOutputIdx: 0, toNodeId: 43, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 63, fromNodeOutputIdx: 0, toNodeId: 65, toNodeInputIdx: 0, weight: 0.7632156484183308, ignore_for_sort: 0}
- {fromNodeId: 65, fromNodeOutputIdx: 0, toNodeId: 65, toNodeInputIdx: 0, weight: 0.0006594577731538648, ignore_for_sort: 0}
- {fromNodeId: 65, fromNodeOutputIdx: 0, toNodeId: 47, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 63, fromNodeOutputIdx: 0, toNodeId: 66, toNodeInputIdx: 0, weight: -0.7953541298440039, ignore_for_sort: 0}
- {fromNodeId: 66, fromNodeOutputIdx: 0, toNodeId: 66, toNodeInputIdx: 0, weight: 0.00030631096706444015, ignore_for_sort: 0}
- {fromNodeId: 66, fromNodeOutputIdx: 0, toNodeId: 51, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 63, fromNodeOutputIdx: 0, toNodeId: 67, toNodeInputIdx: 0, weight: 0.7994177965240654, ignore_for_sort: 0}
- {fromNodeId: 67, fromNodeOutputIdx: 0, toNodeId: 67, toNodeInputIdx: 0, weight: 0.0001504893166095359, ignore_for_sort: 0}
- {fromNodeId: 67, fromNodeOutputIdx: 0, toNodeId: 55, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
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
  sensor_1000_gain.in1.bias: {lower: -0.2, upper: 0.2, description: "sensor yaw -> fl_hip_yaw.in1: bias"}
  "yaw.out1->sensor_1000_gain.in1.weight": {lower: -1.0, upper: 1.0, description: "sensor yaw -> fl_hip_yaw.in1: gain"}
  "sensor_1000_gain.out1->sensor_1000_gain.in1.weight": {lower: 0.0, upper: 0.9, description: "sensor yaw -> fl_hip_yaw.in1: filter pole"}
  sensor_1001_gain.in1.bias: {lower: -0.2, upper: 0.2, description: "sensor yaw -> fr_hip_yaw.in1: bias"}
  "yaw.out1->sensor_1001_gain.in1.weight": {lower: -1.0, upper: 1.0, description: "sensor yaw -> fr_hip_yaw.in1: gain"}
  "sensor_1001_gain.out1->sensor_1001_gain.in1.weight": {lower: 0.0, upper: 0.9, description: "sensor yaw -> fr_hip_yaw.in1: filter pole"}
  sensor_1002_gain.in1.bias: {lower: -0.2, upper: 0.2, description: "sensor yaw -> rl_hip_yaw.in1: bias"}
  "yaw.out1->sensor_1002_gain.in1.weight": {lower: -1.0, upper: 1.0, description: "sensor yaw -> rl_hip_yaw.in1: gain"}
  "sensor_1002_gain.out1->sensor_1002_gain.in1.weight": {lower: 0.0, upper: 0.9, description: "sensor yaw -> rl_hip_yaw.in1: filter pole"}
  sensor_1003_gain.in1.bias: {lower: -0.2, upper: 0.2, description: "sensor yaw -> rr_hip_yaw.in1: bias"}
  "yaw.out1->sensor_1003_gain.in1.weight": {lower: -1.0, upper: 1.0, description: "sensor yaw -> rr_hip_yaw.in1: gain"}
  "sensor_1003_gain.out1->sensor_1003_gain.in1.weight": {lower: 0.0, upper: 0.9, description: "sensor yaw -> rr_hip_yaw.in1: filter pole"}
  sensor_1004_gain.in1.bias: {lower: -0.2, upper: 0.2, description: "sensor roll -> fl_hip_roll.in1: bias"}
  "roll.out1->sensor_1004_gain.in1.weight": {lower: -1.0, upper: 1.0, description: "sensor roll -> fl_hip_roll.in1: gain"}
  "sensor_1004_gain.out1->sensor_1004_gain.in1.weight": {lower: 0.0, upper: 0.9, description: "sensor roll -> fl_hip_roll.in1: filter pole"}
  sensor_1005_gain.in1.bias: {lower: -0.2, upper: 0.2, description: "sensor roll -> fr_hip_roll.in1: bias"}
  "roll.out1->sensor_1005_gain.in1.weight": {lower: -1.0, upper: 1.0, description: "sensor roll -> fr_hip_roll.in1: gain"}
  "sensor_1005_gain.out1->sensor_1005_gain.in1.weight": {lower: 0.0, upper: 0.9, description: "sensor roll -> fr_hip_roll.in1: filter pole"}
  sensor_1006_gain.in1.bias: {lower: -0.2, upper: 0.2, description: "sensor roll -> rl_hip_roll.in1: bias"}
  "roll.out1->sensor_1006_gain.in1.weight": {lower: -1.0, upper: 1.0, description: "sensor roll -> rl_hip_roll.in1: gain"}
  "sensor_1006_gain.out1->sensor_1006_gain.in1.weight": {lower: 0.0, upper: 0.9, description: "sensor roll -> rl_hip_roll.in1: filter pole"}
  sensor_1007_gain.in1.bias: {lower: -0.2, upper: 0.2, description: "sensor roll -> rr_hip_roll.in1: bias"}
  "roll.out1->sensor_1007_gain.in1.weight": {lower: -1.0, upper: 1.0, description: "sensor roll -> rr_hip_roll.in1: gain"}
  "sensor_1007_gain.out1->sensor_1007_gain.in1.weight": {lower: 0.0, upper: 0.9, description: "sensor roll -> rr_hip_roll.in1: filter pole"}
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
