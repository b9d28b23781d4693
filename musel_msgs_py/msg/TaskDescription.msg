# Everything a learner, a selector and an orchestrator need to know of a task (musel_ros.task.TaskSpace): its inputs,
# where inputs are allowed, its effects. Served by the task's node (sim_node, or your robot's: examples/).
string task                    # the task's name, e.g. one_sphere
string config_hash             # content hash of the task's configuration (keys cached test grids; equal hash, equal effects)
InputDimension[] inputs
EffectDimension[] effects
string[] region_dims           # the two linear inputs the allowed region restricts, or none
float64[] region_polygon       # convex polygon over region_dims, counter-clockwise vertices, flat a0,b0,a1,b1,...
float64[] excluded_disks       # disks removed from the polygon, flat ca,cb,radius,...
string region_note             # what the polygon leaves out, for error messages (e.g. the corner behind the diagonal wall)
string keep_out_note           # what a disk is, for error messages (e.g. the second sphere)
uint32[] test_grid             # points per input dimension of the task's test grid (paper Sec. 4.1)
float64 execution_time_s       # the longest one execution may take [s] (0: not said); the graph waits for an Execute
                               # of n rows its call timeout + n x this (musel_ros.task.execute_timeout)
string[] metadata_keys         # task-specific facts (e.g. sphere_radius), values as text
string[] metadata_values
