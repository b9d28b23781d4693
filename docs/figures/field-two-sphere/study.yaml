preset:
  name: field-two-sphere
  description: 'MUSEL against the field on two spheres: the strategies and protocol
    of field-one-sphere, 70 runs.'
  n_iter: 3000
  eval_every: 100
  grid: []
  lp_log_every: 10
  k: 1
  plan:
    two_sphere:
      musel: 10
workers: 2
group_size: 5
ray: null
started: 2026-12-20T00:03:45+0000
runs:
- two_sphere-musel-s0
- two_sphere-musel-s1
- two_sphere-musel-s2
- two_sphere-musel-s3
- two_sphere-musel-s4
- two_sphere-musel-s5
- two_sphere-musel-s6
- two_sphere-musel-s7
- two_sphere-musel-s8
- two_sphere-musel-s9
