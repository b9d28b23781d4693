run:
  task: one_sphere
  strategy: musel
  seed: 4
  n_iter: 3000
  m_init: 1
  m_cand: 500
  k: 1
  eval_every: 100
  grid: []
  holdout: 0
  stop_set: 500
  stop_rule: auto
  stop_window: 0
  stop_threshold: 0.0
  grid_workers: 1
  arm_mode: full
  lp_log_every: 10
  marker_candidates: 50
  execution_retries: 0
  max_failure_share: 0.5
  unsettled: learn
  budget_executions: 0
  budget_s: 0.0
  settings: []
mode: in-process
task_name: one_sphere
world:
  task: one_sphere
  arm_mode: full
  arena_x:
  - 0.34
  - 0.8
  arena_y:
  - -0.26
  - 0.26
  diagonal_leg: 0.18
  wall_height: 0.08
  wall_thickness: 0.02
  sphere_radius: 0.03
  sphere_mass: 0.1
  second_sphere_xy:
  - 0.66
  - -0.06
  box_half_size: 0.03
  box_mass: 0.2
  max_contact_offset: 0.02
  pusher_radius: 0.012
  pusher_length: 0.08
  push_distance: 0.07
  wall_clearance: 0.01
  alpha_range:
  - -1.0471975511965976
  - 1.0471975511965976
  time_step: 0.004166666666666667
  solver_iterations: 50
  lateral_friction: 0.3
  rolling_friction: 0.002
  spinning_friction: 0.001
  sphere_restitution: 0.6
  wall_restitution: 0.8
  hold_time: 0.05
  strike_time: 0.5
  withdraw_height: 0.08
  withdraw_time: 0.1
  motor_force: 300.0
  position_gain: 0.3
  ik_iterations: 100
  ik_residual: 1.0e-06
  motion_ik_iterations: 3
  fast_ik_stride: 8
  rest_speed: 0.001
  rest_steps: 10
  max_settle_time: 10.0
world_hash: 044c8fe38c09d932
test_grid: /root/.cache/musel/grid-one_sphere-044c8fe38c09d932-25x20x20.npz
test_points: 9000
numerics:
  pinned: true
  MKL_CBWR: COMPATIBLE
  NPY_DISABLE_CPU_FEATURES: X86_V3 X86_V4 AVX512_ICL AVX512_SPR
  ATEN_CPU_CAPABILITY: avx2
  GLIBC_TUNABLES: glibc.cpu.hwcaps=-AVX,-AVX2,-FMA,-FMA4
  MUSEL_NATIVE_NUMERICS: ''
code:
  version: 0.1.0
  commit: 5b4e4c74bbcd08fb81d78b4959bd23b633b61ead
  modified: false
command:
- /work/ptime/musel_ros/orchestrator.py
- --group
- /work/ptime/studies/paper/logs/group-0.yaml
- --runs-dir
- /work/ptime/studies/paper/runs
- --no-progress
- --timing
- /work/ptime/studies/paper/logs/group-0.timing.csv
started: 2026-12-25T05:12:12+0000
torch_threads: 1
lockstep_group:
  size: 10
  runs:
  - one_sphere-musel-s0
  - one_sphere-musel-s1
  - one_sphere-musel-s2
  - one_sphere-musel-s3
  - one_sphere-musel-s4
  - one_sphere-musel-s5
  - one_sphere-musel-s6
  - one_sphere-musel-s7
  - one_sphere-musel-s8
  - one_sphere-musel-s9
  world_processes: true
model:
  model: svdkl
  hidden_sizes:
  - 32
  - 64
  - 32
  n_inducing: 20
  learning_rate: 0.005
  m_train: 2000
  batch_size: 64
  effect_scale: 0.0
  initial_noise_std: 0.0
  cholesky_jitter: 0.0001
  jitter_retries: 3
  elbo: fused
  sigma_source: predictive
  kernel: matern52
  exact_noise_floor: 1.0e-06
  refit_growth: 0.1
  refit_iterations: 50
  fit_max_samples: 500
  exact_max_samples: 4000
  fourier_features: 256
  auto_kernels:
  - matern52
  - rbf
  auto_every: 10
  auto_window: 50
  auto_min_scored: 10
  auto_exact_max: 1500
  seed: 4
selector:
  lp_bins:
  - 7
  lp_window: 10
  lp_floor: 0.0001
  lp_normalization: none
  lp_history: every_round
  lp_min_history: 2
  md_space: unit_box
  reference_inputs: 100
task_space:
  inputs:
  - name: alpha
    unit: rad
    kind: angle
    lower: -1.0471975511965976
    upper: 1.0471975511965976
  - name: pos_x
    unit: m
    kind: linear
    lower: 0.43200000000000005
    upper: 0.7080000000000001
  - name: pos_y
    unit: m
    kind: linear
    lower: -0.168
    upper: 0.168
  effects:
  - name: dx
    unit: m
    scale: 0.1
  - name: dy
    unit: m
    scale: 0.1
  region:
    dims:
    - pos_x
    - pos_y
    polygon:
    - - 0.43200000000000005
      - -0.168
    - - 0.7080000000000001
      - -0.168
    - - 0.7080000000000001
      - 0.041892352261675314
    - - 0.5818923522616753
      - 0.168
    - - 0.43200000000000005
      - 0.168
    excluded_disks: []
    note: minus the corner cut off by the diagonal wall
    keep_out_note: the second sphere
effect_scales:
  dx:
    scale: 0.1
    initial_noise_std: 0.01
    source: task
    unit: m
  dy:
    scale: 0.1
    initial_noise_std: 0.01
    source: task
    unit: m
stopping: none
run_uuid: 5e731b3f750947c494a066290054a60e
measure: grid
