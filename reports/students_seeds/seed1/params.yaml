# Every knob the pipeline reads. Stages declare the sections they use.

# The embedded default input: a SYNTHETIC procedural motion library (not motion capture).
library:
  seed: 0
  num_unseen: 4

# Motions to process. Each entry: source file, format (bvh | g1_csv | npz), fps (G1 CSV only:
# the file does not store it), set (standard | extreme | unseen | any label for the reports); a BVH
# entry may add unit (m | cm | mm | inch | foot | cmu) and up_axis (+Y | -Y | +Z | -Z | +X | -X), read
# from the file when absent (a clip on the floor for most of its frames needs its up_axis given).
# Point source at your own LAFAN1/AMASS-derived BVH or G1 CSV/npz files to use real data.
motions:
  walk: {source: data/raw/synthetic/walk.bvh, format: bvh, fps: 0, set: standard}
  jog: {source: data/raw/synthetic/jog.bvh, format: bvh, fps: 0, set: standard}
  turn_in_place: {source: data/raw/synthetic/turn_in_place.bvh, format: bvh, fps: 
      0, set: standard}
  squat: {source: data/raw/synthetic/squat.bvh, format: bvh, fps: 0, set: 
      standard}
  side_step: {source: data/raw/synthetic/side_step.bvh, format: bvh, fps: 0, set: 
      standard}
  arm_dance: {source: data/raw/synthetic/arm_dance.bvh, format: bvh, fps: 0, set: 
      standard}
  jump: {source: data/raw/synthetic/jump.bvh, format: bvh, fps: 0, set: extreme}
  spin_jump: {source: data/raw/synthetic/spin_jump.bvh, format: bvh, fps: 0, set: 
      extreme}
  kick: {source: data/raw/synthetic/kick.bvh, format: bvh, fps: 0, set: extreme}
  cartwheel: {source: data/raw/synthetic/cartwheel.bvh, format: bvh, fps: 0, set: 
      extreme}
  forward_roll: {source: data/raw/synthetic/forward_roll.bvh, format: bvh, fps: 
      0, set: extreme}
  kip_up: {source: data/raw/synthetic/kip_up.bvh, format: bvh, fps: 0, set: 
      extreme}
  unseen_00: {source: data/raw/synthetic/unseen_00.bvh, format: bvh, fps: 0, set: 
      unseen}
  unseen_01: {source: data/raw/synthetic/unseen_01.bvh, format: bvh, fps: 0, set: 
      unseen}
  unseen_02: {source: data/raw/synthetic/unseen_02.bvh, format: bvh, fps: 0, set: 
      unseen}
  unseen_03: {source: data/raw/synthetic/unseen_03.bvh, format: bvh, fps: 0, set: 
      unseen}

# Human -> G1 retargeting (mink differential IK), omx_lib/motion/retarget.py RetargetConfig.
retarget:
  fps: 50.0
  first_frame_iterations: 200
  iterations_per_frame: 4
  convergence_tol: 0.001
  solver: daqp
  damping: 0.1
  posture_cost: 1.0
  contact_height_m: 0.03
  contact_speed_m_s: 0.4
  max_penetration_m: 0.01
  progress: true
  g1_input_heights: ground  # G1 CSV/npz: planted soles onto the floor; keep: the file's heights
  g1_input_joint_limits: clamp  # G1 CSV/npz joints beyond the limits: clamp (counted) or refuse
  max_flagged_share: 1.0  # refuse a motion with a per-frame quality flag on more than this share of frames
  max_target_turn_deg: 30.0
  joint_speed_scale: 1.0  # IK joint speeds up to this x each motor's no-load speed (0: unlimited)
  soles_to_floor: true  # human input: planted soles onto the floor, the body following the stances' height; false: the human's stance heights
  reseed_error_m: 0.05  # a frame whose worst position target is further (m) is solved afresh from the default pose (0: never)

# Motions that get a PPO tracking expert. The default is a small subset sized for 2 CPU cores;
# list more (any key of 'motions') to scale up.
expert_motions:
- walk
- squat
expert:
  # shipped: use the committed GPU-trained expert of a motion (models/shipped_experts/<motion>/, its
  # provenance.json says how it was made) when there is one, else train; train: always train here.
  source: shipped
  init: scratch  # where training starts; shipped: the motion's shipped expert (fine-tuning after its reference moved)
  num_envs: 64
  iterations: 100  # the CPU default's budget (about 30 min for the whole run); a shipped expert replaces it
  backend: batch
  device: cpu
  action_prior: false  # true: PD target q_ref + alpha a (learns faster, not the paper's q0 + alpha a)
  adaptive_sampling: true
  seed: 0
  # 10 rollouts cannot tell 0.9 from 0.99: at 100 the 95 % interval of a 0.99 rate is 0.95-1.00
  eval_rollouts: 100
  log_every: 10
  checkpoint_every: 25
  torch_threads: 1
  compile_env: false  # true: torch.compile the env's per-step tensor work (state read, rewards, terminations, observations, episode starts; ~1 min to compile; benchmarks/RESULTS.md)
  # BeyondMimic starts at 1.0; on the CPU budget that exploration noise makes the action-rate
  # penalty outweigh the tracking reward and episodes shrink (benchmarks/RESULTS.md), so the
  # CPU default starts quieter. The GPU profile (profiles/gpu.yaml) uses 0.5.
  init_noise_std: 0.3
  max_train_minutes: 0.0
  termination_curriculum_iterations: 0  # >0: thresholds relax to start_scale x the paper's, then tighten
  termination_curriculum_start_scale: 1.5

# DAgger distillation (stages distill@flow, distill@mlp_unified): rollouts of the student over
# the expert motions, labelled by each motion's expert (paper Alg. 1).
dagger:
  num_envs: 64
  backend: batch
  device: cpu
  torch_threads: 2  # the physics is idle while the student trains
  processes: 1  # processes on this host, each with num_envs / processes worlds: one per GPU (cuda:0..P-1, NCCL) or CPU processes (gloo)
  matmul_precision: highest  # torch.set_float32_matmul_precision: "high" = TF32 matmuls on a GPU (profiles/gpu_chain.yaml)
  eval_rollouts: 10
  min_expert_success: 0.9  # experts below it are distilled anyway, with a warning in the log and reports
  rounds: 6
  steps_per_round: 250  # control steps per world and round (5 s)
  keep_rounds: 1  # 1 = Alg. 1's buffer reset; K = train on the last K rounds
  beta_start: 0.0  # probability that the expert acts in round 0 (Alg. 1: 0) ...
  beta_decay: 0.5  # ... times decay**round afterwards
  # 10 passes of 256-row batches: at 3 of 1024 the default flow student won 0-1 of 20 episodes (3 seeds),
  # at 10 of 256 13-16 of 20 (benchmarks/RESULTS.md, session 12)
  epochs: 10  # passes over the kept rounds after each round
  batch_size: 256
  learning_rate: 3.0e-4
  seed: 1

# Flow-matching policy: preset small (CPU default) or paper (1024-wide embeddings, MLP
# [2048, 2048, 2048]); any field of omx_lib.policy.flow.FlowPolicyConfig can be overridden.
flow:
  preset: small
  euler_steps: 5
  time_beta_alpha: 1.5
  time_beta_beta: 1.0

# The MSE MLP baseline: `depth` equal hidden layers, widths matched to the flow policy's parameter count.
mlp_unified:
  depth: 3

# The from-scratch multi-motion RL baseline (stage train_scratch): one PPO policy over every motion of
# expert_motions, the expert knobs (omx_lib/train/expert.py ScratchStageConfig) with an env-step
# budget. env_steps 0: the sum of the experts' env steps (the paper's matched comparison); the CPU
# default is a tiny fixed budget (50 iterations of 64 worlds), far below the experts' (reports say so).
scratch:
  env_steps: 76800
  num_envs: 64
  backend: batch
  device: cpu
  action_prior: false
  adaptive_sampling: true
  seed: 0
  log_every: 10
  checkpoint_every: 25
  torch_threads: 1
  init_noise_std: 0.3
  max_train_minutes: 0.0

# Residual post-training (stage posttrain). The ablation grid of the paper's Table 4 runs as DVC
# experiments: `bash tools/ablation.sh` (-> reports/ablation.md).
posttrain:
  mc: true  # the paper's actuator model (torque-speed envelope, friction) in the loop
  adr: true  # "Aggressive" randomization column and relaxed (1.5x) terminations
  ps: true  # knee negative-power penalty
  actuator: nominal  # the actuator model's parameters: nominal (paper's table), identified (sysid's accepted effects), identified_with_proposed (also its proposed effects that are lookups in q)
  num_envs: 64
  iterations: 60
  max_train_minutes: 0.0  # > 0: stop training after this wall time (the GPU profile sets it)
  backend: batch
  device: cpu
  init_noise_std: 0.1  # the residual explores around the base policy's action
  knee_power_weight: -10.0
  eval_rollouts: 10
  seed: 0
  torch_threads: 1
  checkpoint_every: 25  # a stopped posttrain resumes from its last checkpoint

# Table 1's evaluation (stages evaluate@<policy>, evaluate_posttrain): every method in the same
# conditions on the test sets full / extreme / unseen (omx_lib/eval/test_sets.py), every episode counted.
evaluate:
  rollouts: 10  # per 10 s clip, the paper's
  seed: 0
  actuator_model: false  # true: all methods under the actuator model instead of ideal PD servos
  backend: batch
  device: cpu
  torch_threads: 1

# The paper's Q2 and Q3 (stages scalability@<size>, capacity@<size>; report stage scaling_report ->
# reports/scaling.md, figures scalability.png and capacity.png). Every run of both trains at this one
# budget, for each seed, and is evaluated in the `evaluate` conditions. `dagger` and `scratch`
# override those sections' keys. The CPU default is a tiny budget (every run fails; the report says so).
experiments:
  seeds:
  - 0
  - 1
  - 2
  dagger: {num_envs: 32, rounds: 2, steps_per_round: 50, epochs: 2}
  scratch: {env_steps: 7680, num_envs: 32}  # env_steps 0: the sum of the library's experts' env steps

# Q2: each method trained on the first N motions of expert_motions for N in library_sizes (nested
# libraries), all evaluated on the same first `eval_motions` (the paper: libraries growing to its
# whole set, evaluated on the first 10).
scalability:
  library_sizes:
  - 1
  - 2
  eval_motions: 1
  methods:                  # of flow, mlp_unified, scratch

# Q3: flow students of each size (fields of omx_lib.policy.flow.FlowPolicyConfig over the `flow`
# section; `preset: paper` is the paper's size) and MLPs of the same parameter counts, on every expert
# motion. The paper's size takes minutes per DAgger round on 2 CPU cores: add it on a GPU.
  - flow
  - scratch
capacity:
  sizes:
    tiny: {token_mlp: [64, 64], embed_dim: 128, head_mlp: [256, 256]}
    small: {}
    medium: {token_mlp: [256, 256], embed_dim: 512, head_mlp: [1024, 1024]}
  methods:
  - flow
  - mlp_unified
videos:
  seconds: 2.0  # at most: an episode that terminates earlier ends its video there
  fps: 12.5  # a divisor of the 50 Hz control rate
  width: 240
  height: 180

# The default measured input: a synthetic hoisted bench log with effects the nominal actuator
# model does not declare (stage bench_log); stage sysid finds them again.
bench_log:
  group: left_leg
  duration_s: 20.0
  rate_hz: 500.0
  amplitude_rad: 0.5
  f0_hz: 0.2
  f1_hz: 6.0
  seed: 0
  effects:
    torque_gain: {left_knee_joint: 0.15}
    coulomb_nm: {left_hip_pitch_joint: 1.5}
    delay_samples: 3
    armature_kg_m2: {left_ankle_pitch_joint: 0.0036}  # +50 % of the two 5020 rotors' reflected inertia
    # Out of the library (sysid must propose it, not claim it): a cogging torque A sin(n q).
    cogging_nm: {left_hip_roll_joint: 1.0}
    cogging_periods: {left_hip_roll_joint: 10.0}
  # On-ground log of this motion's expert tracking it (falls included), same effects except armature
  # and delay; written when the expert exists.
  tracking: {motion: walk, duration_s: 10.0, seed: 0}

sysid:
  joints: []  # empty: the excited group named in a bench log's metadata
  train_share: 0.7
  top_k: 3  # candidates tried per group of residual columns (a joint's actuator or dynamics column) per round
  max_effects: 100  # a safety cap only: the loop runs until no candidate passes
  min_relative_drop: 0.01  # an accepted effect lowers the held-out RMSE of its columns by at least this share
  max_relative_ci_width: 1.0  # a parameter's 95 % interval (in torque) may span at most this x the effect's torque
  max_fit_samples: 30000  # a longer log is fitted and scored on evenly spread windows of fit_window_s, this many samples in all
  fit_window_s: 10.0
  seed: 0
  gains_if_missing: refuse  # a log without kp/kd: refuse, or nominal (the G1's built-in gains)
