# ROS 2 parameters of the MUSEL graph for the box task (beyond the paper: 4 inputs, 3 effects; the paper's model
# and LP settings): pass to every node,
#   ros2 run musel_ros sim_node --ros-args --params-file config/box.yaml   (and learner_node, selector_node)
#   scripts/start_nodes.sh --params-file config/box.yaml
# Every key is a declared, read-only parameter of its node (ros2 param describe /musel/<node> <name> says what it
# means); a misspelt key stops the node at start with one line. Installed to share/musel_ros/config/.
/musel/sim:
  ros__parameters:
    task: box
    arm_mode: full                # full: the arm pushes and the box settles in one world; fast: settle arm-less
    box_half_size: 0.03           # the pushed cube: 6 cm edge
    box_mass: 0.2
    max_contact_offset: 0.02      # the push line shifted by up to +-2 cm along the pushed face
/musel/learner:
  ros__parameters:
    hidden_sizes: [32, 64, 32]    # MLP 5-32-64-32 (sin, cos of alpha; x, y, offset)
    n_inducing: 20
    learning_rate: 0.005
    m_train: 2000                 # prioritized training: the m_train least-trained samples per round
    batch_size: 64
    sigma_source: predictive      # sigma(x): the total predictive std (latent + noise), Sec. 3.3
    seed: 0                       # a run's Reset sets its own seed
    torch_threads: 1
    lease_timeout: 10.0           # s after the holding run's last call until its lease of the graph lapses
/musel/selector:
  ros__parameters:
    lp_bins: [7]                  # 7 LP regions per input dimension: 7^4 over (alpha, pos_x, pos_y, offset)
    lp_window: 10                 # p: rounds in the LP slope (Eq. 7)
    lp_floor: 0.0001
    lp_normalization: none        # Eq. 7 as written (docs/READINGS.md)
    lp_history: every_round
    lp_min_history: 2
    md_space: unit_box
/musel/experiment:                # experiment_node (start_nodes.sh --experiment): a run as an action
  ros__parameters:
    runs_dir: runs                # where run folders are created (relative: to the node's working directory)
    call_timeout: 60.0            # s per service call of a run
    wait_timeout: 30.0            # s a run waits for the graph, and a goal for it to come up
    max_reconnects: 3
    reconnect_timeout: 120.0
    feedback_period: 0.25         # least s between two feedback messages (evaluations: always)
