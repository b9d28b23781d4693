run:
  task: examples/planar_arm.py:TASK
  strategy: kmeanspp
  seed: 4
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
task_spec: examples/planar_arm.py:TASK
task_name: planar_arm
world_hash: 2332f3468cc65c07
test_grid: /root/.cache/musel/grid-planar_arm-2332f3468cc65c07-25x25.npz
test_points: 625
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
- /work/main/studies/field-examples/logs/group-2.yaml
- --runs-dir
- /work/main/studies/field-examples/runs
- --no-progress
- --timing
- /work/main/studies/field-examples/logs/group-2.timing.csv
started: 2026-12-22T13:18:40+0000
torch_threads: 1
lockstep_group:
  size: 10
  runs:
  - planar_arm-maxdet-s0
  - planar_arm-maxdet-s1
  - planar_arm-maxdet-s2
  - planar_arm-maxdet-s3
  - planar_arm-maxdet-s4
  - planar_arm-kmeanspp-s0
  - planar_arm-kmeanspp-s1
  - planar_arm-kmeanspp-s2
  - planar_arm-kmeanspp-s3
  - planar_arm-kmeanspp-s4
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
  - name: q1
    unit: rad
    kind: angle
    lower: -1.5707963267948966
    upper: 1.5707963267948966
  - name: q2
    unit: rad
    kind: angle
    lower: 0.2
    upper: 2.6
  effects:
  - name: x
    unit: m
    scale: 0.0
  - name: y
    unit: m
    scale: 0.0
  - name: phi
    unit: rad
    scale: 0.0
  region: null
effect_scales:
  x:
    scale: 0.20714052593531804
    initial_noise_std: 0.020714052593531804
    source: test grid
    unit: m
  y:
    scale: 0.2734901738293162
    initial_noise_std: 0.027349017382931617
    source: test grid
    unit: m
  phi:
    scale: 1.1878577157539207
    initial_noise_std: 0.11878577157539208
    source: test grid
    unit: rad
stopping: none
run_uuid: cab1651b4f01481b9ea88ab5bd29fb8b
measure: grid
