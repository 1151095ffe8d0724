find_package(fmt REQUIRED)
exoservo_add_module(control
  SOURCES
    src/adaptive_jacobian_controller.cpp
    src/adaptive_tde_controller.cpp
    src/cartesian_exercise.cpp
    src/controller_file.cpp
    src/exercise.cpp
    src/joint_controllers.cpp
    src/loop_config.cpp
    src/patient_envelope.cpp
    src/reference_generator.cpp
    src/resistance_monitor.cpp
    src/supervisor.cpp
    src/supervisor_file.cpp
    src/session_loop.cpp
    src/session_phase.cpp
    src/session_tick.cpp
    src/task_clock.cpp
    src/therapy_task.cpp
    src/trajectory.cpp
  PUBLIC_DEPS exoservo::kinematics exoservo::adaptive
  PRIVATE_DEPS fmt::fmt)
