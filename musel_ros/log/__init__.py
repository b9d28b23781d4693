"""The run log: every message of a run in MCAP files in the ROS 2 (rosbag2) layout, written and read without ROS
(schema: message definitions and channel metadata; writer: McapWriter; reader: read_log and experience rows)."""
