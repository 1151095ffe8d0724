exoservo_add_module(kinematics
  SOURCES
    src/anthropometrics.cpp
    src/dynamic_regressor.cpp
    src/dynamics.cpp
    src/forward_kinematics.cpp
    src/jacobian.cpp
    src/pseudo_inverse.cpp
    src/regressor.cpp
    src/robot_file.cpp
    src/robot_model.cpp
    src/swivel_angle.cpp
  PUBLIC_DEPS exoservo::core)
