preset:
  name: field-one-sphere
  description: 'MUSEL against the field on one sphere: random, md, musel, gsy, igs,
    lcmd, bait x 10 seeds, the paper''s'
  n_iter: 3000
  eval_every: 100
  grid: []
  lp_log_every: 10
  k: 1
  plan:
    one_sphere:
      lcmd: 10
workers: 2
group_size: 10
ray: null
started: 2026-12-19T21:49:20+0000
runs:
- one_sphere-lcmd-s0
- one_sphere-lcmd-s1
- one_sphere-lcmd-s2
- one_sphere-lcmd-s3
- one_sphere-lcmd-s4
- one_sphere-lcmd-s5
- one_sphere-lcmd-s6
- one_sphere-lcmd-s7
- one_sphere-lcmd-s8
- one_sphere-lcmd-s9
