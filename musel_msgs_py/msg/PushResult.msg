# Outcome of one push(alpha) at the sphere's chosen initial position.
float64 alpha            # push angle [rad], in the task's alpha range
float64 pos_x            # initial x of the pushed sphere [m], world frame
float64 pos_y            # initial y of the pushed sphere [m], world frame
float64 effect_dx        # displacement of the pushed sphere after it came to rest [m]
float64 effect_dy        # [m]
float64 second_dx        # displacement of the second sphere [m] (0 in the one_sphere task)
float64 second_dy        # [m]
bool settled             # false: the time cap ended the settle phase before the rest rule held
float64 sim_time         # simulated seconds from the start of the strike to rest (or the cap) [s]
