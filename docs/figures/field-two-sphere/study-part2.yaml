preset:
  name: field-two-sphere
  description: 'MUSEL against the field on two spheres: the strategies, seeds and
    protocol of field-one-sphere, 130 runs.'
  n_iter: 3000
  eval_every: 100
  grid: []
  lp_log_every: 10
  k: 1
  plan:
    two_sphere:
      musel: 20
      igs: 20
workers: 2
group_size: 10
ray: null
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
- two_sphere-musel-s10
- two_sphere-musel-s11
- two_sphere-musel-s12
- two_sphere-musel-s13
- two_sphere-musel-s14
- two_sphere-musel-s15
- two_sphere-musel-s16
- two_sphere-musel-s17
- two_sphere-musel-s18
- two_sphere-musel-s19
- two_sphere-igs-s0
- two_sphere-igs-s1
- two_sphere-igs-s2
- two_sphere-igs-s3
- two_sphere-igs-s4
- two_sphere-igs-s5
- two_sphere-igs-s6
- two_sphere-igs-s7
- two_sphere-igs-s8
- two_sphere-igs-s9
- two_sphere-igs-s10
- two_sphere-igs-s11
- two_sphere-igs-s12
- two_sphere-igs-s13
- two_sphere-igs-s14
- two_sphere-igs-s15
- two_sphere-igs-s16
- two_sphere-igs-s17
- two_sphere-igs-s18
- two_sphere-igs-s19
parts:
- started: 2026-12-22T12:47:11+0000
  workers: 2
  group_size: 10
  ray: null
  to_run: 20
  estimated_s: 1416.1
  finished: 2026-12-22T13:10:56+0000
  elapsed_s: 1424.5
  ran: 20
  failed: 0
  interrupted: false
