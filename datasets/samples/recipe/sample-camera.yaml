# The sample's simulated Kinect v1: the shipped one (config/vision/simulated-kinect.yaml) without
# sensor noise and with a plain background, so that its PNGs compress to a few kB (noise makes
# each 160 kB): the sample stays under 5 MB. Everything else, blur and distortion included, is the
# shipped camera's.
simulated_camera:
  distortion: true
  supersampling: 4
  white_level: 220
  black_level: 30
  background_mean: 120
  background_contrast: 0
  exposure_gain: 1.0
  exposure_offset: 0.0
  blur_sigma_px: 0.7
  noise_std: 0.0
  latency_s: 0.075             # Kinect v1 RGB: 60–90 ms from exposure to the host
  drop_probability: 0.01
  occlusion_probability: 0.0
  occlusion_max_fraction: 0.5
  ideal_position_std_m: 0.001
  ideal_rotation_std_deg: 0.2
