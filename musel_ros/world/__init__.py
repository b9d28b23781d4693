"""The push world: its settings (config, no pybullet), the pybullet scene, the push, and cached test grids."""
