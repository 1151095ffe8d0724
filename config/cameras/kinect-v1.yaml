# Microsoft Kinect v1 (Xbox 360) RGB camera, 640×480 at 30 Hz: typical intrinsics, of the values
# published for the Kinect's RGB sensor by N. Burrus (Kinect calibration, 2011) and in the ROS
# openni_camera defaults (fx ≈ fy ≈ 525 px). ROS camera_info format; frame_rate_hz is exoservo's.
image_width: 640
image_height: 480
camera_name: kinect_v1_rgb
camera_matrix:
  rows: 3
  cols: 3
  data: [529.215, 0.0, 328.943, 0.0, 525.564, 267.481, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.2645, -0.8399, -0.0019922, 0.0014372, 0.9119]
frame_rate_hz: 30
