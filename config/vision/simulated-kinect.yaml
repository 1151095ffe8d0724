# The simulated Kinect v1 RGB camera (vision::SimulatedCameraConfig).
simulated_camera:
  distortion: true
  supersampling: 4
  white_level: 220
  black_level: 30
  background_mean: 120
  background_contrast: 50
  exposure_gain: 1.0
  exposure_offset: 0.0
  blur_sigma_px: 0.7
  noise_std: 2.0
  latency_s: 0.075             # Kinect v1 RGB: 60–90 ms from exposure to the host
  # Each frame's latency within latency_s ± this (uniform: 60–90 ms), and its stamp's error
  # (standard deviation): the less friendly plant's timing (issue 14, item 7; docs/simulation.md).
  latency_jitter_s: 0.015
  timestamp_noise_s: 0.002
  drop_probability: 0.01
  occlusion_probability: 0.0
  occlusion_max_fraction: 0.5
  ideal_position_std_m: 0.001
  ideal_rotation_std_deg: 0.2
