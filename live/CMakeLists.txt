find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# The live runtime (docs/architecture.md): a session against a robot over the driver protocol on
# the wall clock: the pacer on absolute deadlines, the camera's capture and tracker threads, the
# real-time setup of the loop's thread, the status line.
exoservo_add_module(live
  SOURCES src/live_camera.cpp src/live_pacer.cpp src/live_session.cpp src/realtime_setup.cpp
  PUBLIC_DEPS exoservo::session exoservo::robotlink exoservo::vision Threads::Threads
  PRIVATE_DEPS fmt::fmt nlohmann_json::nlohmann_json)
