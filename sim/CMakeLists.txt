find_package(mujoco REQUIRED)
exoservo_add_module(sim
  SOURCES src/board_views.cpp src/camera_rig.cpp src/cuff.cpp src/mjcf.cpp src/plant.cpp src/plant_config.cpp src/session.cpp src/simulated_run.cpp src/simulated_world.cpp src/simulation_config.cpp src/subject.cpp src/transmission.cpp src/true_model.cpp src/uncertainty.cpp
  PUBLIC_DEPS exoservo::session exoservo::control exoservo::vision
  PRIVATE_DEPS mujoco::mujoco)
