find_package(mujoco REQUIRED)
exoservo_add_module(sim
  SOURCES src/camera_rig.cpp src/cartesian_session.cpp src/mjcf.cpp src/plant.cpp src/plant_config.cpp src/subject.cpp src/true_model.cpp src/simulation.cpp
  PUBLIC_DEPS exoservo::control exoservo::vision
  PRIVATE_DEPS mujoco::mujoco)
