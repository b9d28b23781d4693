preset:
  name: field-lp
  description: musel with LP measured on new samples (lp_history=acquisition) x 10
    seeds on both sphere tasks, the paper's
  n_iter: 3000
  eval_every: 100
  grid: []
  lp_log_every: 10
  k: 1
  plan:
    one_sphere:
      musel@lp_history=acquisition: 10
    two_sphere:
      musel@lp_history=acquisition: 10
workers: 2
group_size: 10
ray: null
started: 2026-12-17T13:56:29+0000
runs:
- one_sphere-musel@lp_history=acquisition-s0
- one_sphere-musel@lp_history=acquisition-s1
- one_sphere-musel@lp_history=acquisition-s2
- one_sphere-musel@lp_history=acquisition-s3
- one_sphere-musel@lp_history=acquisition-s4
- one_sphere-musel@lp_history=acquisition-s5
- one_sphere-musel@lp_history=acquisition-s6
- one_sphere-musel@lp_history=acquisition-s7
- one_sphere-musel@lp_history=acquisition-s8
- one_sphere-musel@lp_history=acquisition-s9
- two_sphere-musel@lp_history=acquisition-s0
- two_sphere-musel@lp_history=acquisition-s1
- two_sphere-musel@lp_history=acquisition-s2
- two_sphere-musel@lp_history=acquisition-s3
- two_sphere-musel@lp_history=acquisition-s4
- two_sphere-musel@lp_history=acquisition-s5
- two_sphere-musel@lp_history=acquisition-s6
- two_sphere-musel@lp_history=acquisition-s7
- two_sphere-musel@lp_history=acquisition-s8
- two_sphere-musel@lp_history=acquisition-s9
