run:
  task: examples/throw.py:TASK
  strategy: kmeanspp
  seed: 2
  n_iter: 300
  m_init: 1
  m_cand: 500
  k: 1
  eval_every: 50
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
task_spec: examples/throw.py:TASK
task_name: throw
world_hash: bfdf6621aebedd97
test_grid: /root/.cache/musel/grid-throw-bfdf6621aebedd97-10x10x6.npz
test_points: 600
numerics:
  pinned: true
  MKL_CBWR: COMPATIBLE
  NPY_DISABLE_CPU_FEATURES: X86_V3 X86_V4 AVX512_ICL AVX512_SPR
  ATEN_CPU_CAPABILITY: avx2
  GLIBC_TUNABLES: glibc.cpu.hwcaps=-AVX,-AVX2,-FMA,-FMA4
  MUSEL_NATIVE_NUMERICS: ''
code:
  version: 0.1.0
  commit: bb6fe4ef6ab2114c461564aa6941b2a2e1c69425
  modified: false
command:
- /work/main/musel_ros/orchestrator.py
- --group
- /work/main/studies/field-examples/logs/group-0.yaml
- --runs-dir
- /work/main/studies/field-examples/runs
- --no-progress
- --timing
- /work/main/studies/field-examples/logs/group-0.timing.csv
started: 2026-12-22T13:10:59+0000
torch_threads: 1
lockstep_group:
  size: 10
  runs:
  - throw-maxdet-s0
  - throw-maxdet-s1
  - throw-maxdet-s2
  - throw-maxdet-s3
  - throw-maxdet-s4
  - throw-kmeanspp-s0
  - throw-kmeanspp-s1
  - throw-kmeanspp-s2
  - throw-kmeanspp-s3
  - throw-kmeanspp-s4
  world_processes: true
model:
  model: auto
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
  seed: 2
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
  - name: elevation
    unit: rad
    kind: linear
    lower: 0.1
    upper: 1.4
  - name: speed
    unit: m/s
    kind: linear
    lower: 1.0
    upper: 5.0
  - name: height
    unit: m
    kind: linear
    lower: 0.0
    upper: 0.5
  effects:
  - name: range
    unit: m
    scale: 0.0
  - name: flight_time
    unit: s
    scale: 0.0
  - name: drift
    unit: m
    scale: 0.0
  region: null
effect_scales:
  range:
    scale: 0.7089949025993003
    initial_noise_std: 0.07089949025993003
    source: test grid
    unit: m
  flight_time:
    scale: 0.22685979270399023
    initial_noise_std: 0.022685979270399025
    source: test grid
    unit: s
  drift:
    scale: 0.0062788621600655915
    initial_noise_std: 0.0006278862160065591
    source: test grid
    unit: m
stopping: none
run_uuid: 882bf6c02360445790f4c33c87cb7b5a
measure: grid
