exoservo_add_module(adaptive
  SOURCES src/camera_fusion.cpp src/estimated_kinematics.cpp src/joint_observer.cpp src/filtered_regressor.cpp src/kinematic_adaptation.cpp src/time_delay_estimation.cpp
  PUBLIC_DEPS exoservo::kinematics)
