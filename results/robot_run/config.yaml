run:
  task: served
  strategy: musel
  seed: 0
  n_iter: 100000
  m_init: 1
  m_cand: 500
  k: 1
  eval_every: 1
  grid:
  - 0
  holdout: 20
  stop_set: 500
  stop_rule: auto
  stop_window: 0
  stop_threshold: 0.0
  grid_workers: 2
  arm_mode: full
  lp_log_every: 10
  marker_candidates: 50
  execution_retries: 0
  max_failure_share: 0.5
  unsettled: learn
  budget_executions: 120
  budget_s: 0.0
  settings: []
mode: graph
task_served: robot
task_name: robot
world_hash: f9a2f6ed96cf6acd
test_grid: ''
test_points: 0
numerics:
  pinned: true
  MKL_CBWR: COMPATIBLE
  NPY_DISABLE_CPU_FEATURES: X86_V3 X86_V4 AVX512_ICL AVX512_SPR
  ATEN_CPU_CAPABILITY: avx2
  GLIBC_TUNABLES: glibc.cpu.hwcaps=-AVX,-AVX2,-FMA,-FMA4
  MUSEL_NATIVE_NUMERICS: ''
code:
  version: 0.1.0
  commit: 9c21e9eba3faf4e8a3ce8fa7f8374c50e4493b17
  modified: true
command:
- .venv/bin/musel-run
- --task
- served
- --grid
- none
- --holdout
- '20'
- --n-iter
- '100000'
- --eval-every
- '1'
- --budget-executions
- '120'
- --runs-dir
- /tmp/robotrun
- --run-id
- robot
- --no-progress
started: 2026-12-22T03:28:23+0000
nodes:
  /musel/sim:
    diagnostics_period: 1.0
    start_type_description_service: true
    use_sim_time: false
  /musel/learner:
    auto_every: 10
    auto_exact_max: 1500
    auto_kernels:
    - matern52
    - rbf
    auto_min_scored: 10
    auto_window: 50
    batch_size: 64
    checkpoint_dir: /root/.cache/musel/checkpoints
    cholesky_jitter: 0.0001
    diagnostics_period: 1.0
    effect_scale: 0.0
    elbo: fused
    exact_max_samples: 4000
    exact_noise_floor: 1.0e-06
    fit_max_samples: 500
    fourier_features: 256
    hidden_sizes:
    - 32
    - 64
    - 32
    initial_noise_std: 0.0
    jitter_retries: 3
    kernel: matern52
    learning_rate: 0.005
    lease_timeout: 10.0
    m_train: 2000
    max_rounds: 100
    max_rows: 100000
    model: default
    n_inducing: 20
    refit_growth: 0.1
    refit_iterations: 50
    seed: 0
    sigma_source: predictive
    start_type_description_service: true
    task_service: /musel/sim/describe_task
    torch_threads: 1
    use_sim_time: false
  /musel/selector:
    diagnostics_period: 1.0
    errors_service: /musel/learner/training_errors
    features_service: /musel/learner/features
    learner_timeout: 5.0
    lp_bins:
    - 7
    lp_floor: 0.0001
    lp_history: every_round
    lp_min_history: 2
    lp_normalization: none
    lp_window: 10
    max_candidates: 100000
    md_space: unit_box
    predict_service: /musel/learner/predict
    start_type_description_service: true
    task_service: /musel/sim/describe_task
    use_sim_time: false
sim_nodes:
- /musel/sim
execution_time_s: 1.5
task_space:
  inputs:
  - name: u
    unit: m
    kind: linear
    lower: 0.0
    upper: 1.0
  - name: v
    unit: m
    kind: linear
    lower: 0.0
    upper: 1.0
  effects:
  - name: dx
    unit: m
    scale: 0.05
  - name: dy
    unit: m
    scale: 0.05
  region: null
effect_scales:
  dx:
    scale: 0.05
    initial_noise_std: 0.005
    source: task
    unit: m
  dy:
    scale: 0.05
    initial_noise_std: 0.005
    source: task
    unit: m
stopping: prequential_plateau (window 8, threshold 0.1)
run_uuid: 6dfe39bfa38748999c331ff7c1edebef
holdout:
  points: 20
  executions: 20
measure: holdout
