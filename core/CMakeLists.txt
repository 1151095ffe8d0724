configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
exoservo_add_module(core
  SOURCES src/clock.cpp src/config_node.cpp src/error.cpp src/measurement_mailbox.cpp src/number_text.cpp src/statistics.cpp src/stop_signals.cpp src/number_list.cpp src/pose_measurement.cpp ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp)
# Boost.Lockfree (header-only) is used in one source file, behind the mailbox's interface.
find_package(Boost 1.66 REQUIRED)
target_link_libraries(exoservo_core PRIVATE Boost::headers)
