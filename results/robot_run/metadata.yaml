rosbag2_bagfile_information:
  version: 9
  storage_identifier: mcap
  duration:
    nanoseconds: 27611275263
  starting_time:
    nanoseconds_since_epoch: 1797910123388013247
  message_count: 152
  topics_with_message_count:
  - topic_metadata:
      name: /diagnostics
      type: diagnostic_msgs/msg/DiagnosticArray
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 10
        reliability: reliable
        durability: volatile
        deadline:
          sec: 9223372036
          nsec: 854775807
        lifespan:
          sec: 9223372036
          nsec: 854775807
        liveliness: automatic
        liveliness_lease_duration:
          sec: 9223372036
          nsec: 854775807
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_5a8a36efb05fb25070fa0fb3810290c0e6cd4862b54a8fb975a1ee8dc55a333e
    message_count: 83
  - topic_metadata:
      name: /musel/experience
      type: musel_msgs/msg/Experience
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 10
        reliability: reliable
        durability: volatile
        deadline:
          sec: 9223372036
          nsec: 854775807
        lifespan:
          sec: 9223372036
          nsec: 854775807
        liveliness: automatic
        liveliness_lease_duration:
          sec: 9223372036
          nsec: 854775807
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_cfa8a9557eb00ad199db47b916c870e2705782e33e4fda6e68f03d8185a11ef0
    message_count: 23
  - topic_metadata:
      name: /musel/learner/training_status
      type: musel_msgs/msg/TrainingStatus
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 10
        reliability: reliable
        durability: volatile
        deadline:
          sec: 9223372036
          nsec: 854775807
        lifespan:
          sec: 9223372036
          nsec: 854775807
        liveliness: automatic
        liveliness_lease_duration:
          sec: 9223372036
          nsec: 854775807
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_abe7c2e315d57444a89eedd79cc7114ceeaefb4de404b3a01911d66ad33a3fb6
    message_count: 22
  - topic_metadata:
      name: /musel/evaluation
      type: musel_msgs/msg/Evaluation
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 10
        reliability: reliable
        durability: volatile
        deadline:
          sec: 9223372036
          nsec: 854775807
        lifespan:
          sec: 9223372036
          nsec: 854775807
        liveliness: automatic
        liveliness_lease_duration:
          sec: 9223372036
          nsec: 854775807
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_a6c48c8f8ceefc4d9e113b17cda4a87eeeb24bcfd54d3ddf918f015bed20f2ad
    message_count: 22
  - topic_metadata:
      name: /musel/selector/learning_progress
      type: musel_msgs/msg/LearningProgressSnapshot
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 10
        reliability: reliable
        durability: volatile
        deadline:
          sec: 9223372036
          nsec: 854775807
        lifespan:
          sec: 9223372036
          nsec: 854775807
        liveliness: automatic
        liveliness_lease_duration:
          sec: 9223372036
          nsec: 854775807
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_4426e4267e0fef3900fa786e7aab596ed6e44bc350e91fa2b5e2ed910a028cc5
    message_count: 2
  compression_format: ''
  compression_mode: ''
  relative_file_paths:
  - experiences.mcap
  files:
  - path: experiences.mcap
    starting_time:
      nanoseconds_since_epoch: 1797910123388013247
    duration:
      nanoseconds: 27611275263
    message_count: 152
  custom_data:
    written_by: musel_ros.log
  ros_distro: jazzy
