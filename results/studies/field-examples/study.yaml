preset:
  name: quick
  description: 'The paper''s comparisons in under an hour on this 2-core machine:
    1000 iterations, eval every 50, paper grids.'
  n_iter: 300
  eval_every: 50
  grid: []
  lp_log_every: 10
  k: 1
  plan:
    examples/throw.py:TASK:
      maxdet: 5
      kmeanspp: 5
      ivr: 5
      epig: 5
    examples/planar_arm.py:TASK:
      maxdet: 5
      kmeanspp: 5
      ivr: 5
      epig: 5
workers: 2
group_size: 10
ray: null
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
- throw-ivr-s0
- throw-ivr-s1
- throw-ivr-s2
- throw-ivr-s3
- throw-ivr-s4
- throw-epig-s0
- throw-epig-s1
- throw-epig-s2
- throw-epig-s3
- throw-epig-s4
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
- planar_arm-ivr-s0
- planar_arm-ivr-s1
- planar_arm-ivr-s2
- planar_arm-ivr-s3
- planar_arm-ivr-s4
- planar_arm-epig-s0
- planar_arm-epig-s1
- planar_arm-epig-s2
- planar_arm-epig-s3
- planar_arm-epig-s4
parts:
- started: 2026-12-22T13:10:57+0000
  workers: 2
  group_size: 10
  ray: null
  to_run: 40
  estimated_s: 622.5
  finished: 2026-12-22T13:30:03+0000
  elapsed_s: 1146.3
  ran: 40
  failed: 0
  interrupted: false
