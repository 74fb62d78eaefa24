library:
  seed: 0
  num_unseen: 4
motions:
  walk:
    source: data/raw/synthetic/walk.bvh
    format: bvh
    fps: 0
    set: standard
  jog:
    source: data/raw/synthetic/jog.bvh
    format: bvh
    fps: 0
    set: standard
  turn_in_place:
    source: data/raw/synthetic/turn_in_place.bvh
    format: bvh
    fps: 0
    set: standard
  squat:
    source: data/raw/synthetic/squat.bvh
    format: bvh
    fps: 0
    set: standard
  side_step:
    source: data/raw/synthetic/side_step.bvh
    format: bvh
    fps: 0
    set: standard
  arm_dance:
    source: data/raw/synthetic/arm_dance.bvh
    format: bvh
    fps: 0
    set: standard
  jump:
    source: data/raw/synthetic/jump.bvh
    format: bvh
    fps: 0
    set: extreme
  spin_jump:
    source: data/raw/synthetic/spin_jump.bvh
    format: bvh
    fps: 0
    set: extreme
  kick:
    source: data/raw/synthetic/kick.bvh
    format: bvh
    fps: 0
    set: extreme
  cartwheel:
    source: data/raw/synthetic/cartwheel.bvh
    format: bvh
    fps: 0
    set: extreme
  forward_roll:
    source: data/raw/synthetic/forward_roll.bvh
    format: bvh
    fps: 0
    set: extreme
  kip_up:
    source: data/raw/synthetic/kip_up.bvh
    format: bvh
    fps: 0
    set: extreme
  unseen_00:
    source: data/raw/synthetic/unseen_00.bvh
    format: bvh
    fps: 0
    set: unseen
  unseen_01:
    source: data/raw/synthetic/unseen_01.bvh
    format: bvh
    fps: 0
    set: unseen
  unseen_02:
    source: data/raw/synthetic/unseen_02.bvh
    format: bvh
    fps: 0
    set: unseen
  unseen_03:
    source: data/raw/synthetic/unseen_03.bvh
    format: bvh
    fps: 0
    set: unseen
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
  g1_input_heights: ground
  g1_input_joint_limits: clamp
  max_flagged_share: 1.0
  max_target_turn_deg: 30.0
  joint_speed_scale: 1.0
  soles_to_floor: true
  reseed_error_m: 0.05
expert_motions:
- walk
- squat
- jump
expert:
  source: shipped
  init: scratch
  num_envs: 4096
  iterations: 100000
  backend: warp
  device: cuda:0
  action_prior: false
  adaptive_sampling: true
  seed: 0
  eval_rollouts: 100
  log_every: 5
  checkpoint_every: 25
  torch_threads: 2
  compile_env: false
  init_noise_std: 0.5
  max_train_minutes: 6.0
  termination_curriculum_iterations: 0
  termination_curriculum_start_scale: 1.5
dagger:
  num_envs: 4096
  backend: warp
  device: cuda:0
  torch_threads: 2
  processes: 1
  matmul_precision: high
  eval_rollouts: 10
  min_expert_success: 0.9
  rounds: 10
  steps_per_round: 250
  keep_rounds: 1
  beta_start: 0.0
  beta_decay: 0.5
  epochs: 5
  batch_size: 4096
  learning_rate: 0.0003
  seed: 0
flow:
  preset: paper
  euler_steps: 5
  time_beta_alpha: 1.5
  time_beta_beta: 1.0
mlp_unified:
  depth: 3
scratch:
  env_steps: 0
  num_envs: 4096
  backend: warp
  device: cuda:0
  action_prior: false
  adaptive_sampling: true
  seed: 0
  log_every: 10
  checkpoint_every: 25
  torch_threads: 1
  init_noise_std: 0.3
  max_train_minutes: 2.0
posttrain:
  mc: true
  adr: true
  ps: false
  actuator: nominal
  num_envs: 4096
  iterations: 100000
  max_train_minutes: 3.0
  backend: warp
  device: cuda:0
  init_noise_std: 0.1
  knee_power_weight: -10.0
  eval_rollouts: 10
  seed: 0
  torch_threads: 1
  checkpoint_every: 25
evaluate:
  rollouts: 10
  seed: 0
  actuator_model: false
  backend: warp
  device: cuda:0
  torch_threads: 1
experiments:
  seeds:
  - 0
  - 1
  - 2
  dagger:
    num_envs: 4096
    rounds: 5
    steps_per_round: 250
    epochs: 5
    batch_size: 4096
  scratch:
    env_steps: 0
    num_envs: 4096
scalability:
  library_sizes:
  - 1
  - 6
  - 12
  - 17
  eval_motions: 1
  methods:
  - flow
  - scratch
capacity:
  sizes:
    small:
      preset: small
    medium:
      preset: small
      token_mlp:
      - 256
      - 256
      embed_dim: 512
      head_mlp:
      - 1024
      - 1024
    paper:
      preset: paper
  methods:
  - flow
  - mlp_unified
videos:
  seconds: 2.0
  fps: 12.5
  width: 240
  height: 180
bench_log:
  group: left_leg
  duration_s: 20.0
  rate_hz: 500.0
  amplitude_rad: 0.5
  f0_hz: 0.2
  f1_hz: 6.0
  seed: 0
  effects:
    torque_gain:
      left_knee_joint: 0.15
    coulomb_nm:
      left_hip_pitch_joint: 1.5
    delay_samples: 3
    armature_kg_m2:
      left_ankle_pitch_joint: 0.0036
    cogging_nm:
      left_hip_roll_joint: 1.0
    cogging_periods:
      left_hip_roll_joint: 10.0
  tracking:
    motion: walk
    duration_s: 10.0
    seed: 0
sysid:
  joints: []
  train_share: 0.7
  top_k: 3
  max_effects: 100
  min_relative_drop: 0.01
  max_relative_ci_width: 1.0
  max_fit_samples: 30000
  fit_window_s: 10.0
  seed: 0
  gains_if_missing: refuse
