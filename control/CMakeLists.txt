find_package(fmt REQUIRED)
exoservo_add_module(control
  SOURCES
    src/controller_file.cpp
    src/exercise.cpp
    src/joint_controllers.cpp
    src/supervisor.cpp
    src/supervisor_file.cpp
    src/therapy_tick.cpp
    src/trajectory.cpp
  PUBLIC_DEPS exoservo::kinematics
  PRIVATE_DEPS fmt::fmt)
