find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
# The replay runtime (docs/architecture.md): a recorded dataset run back through the one loop in
# virtual time, its driver, clock and pacer, the read-ahead and write-behind threads; the
# camera-only replay and the import of a video as a camera-only dataset.
exoservo_add_module(replay
  SOURCES src/dataset_import.cpp src/replay_camera_only.cpp src/replay_files.cpp src/replay_log.cpp
          src/replay_pacer.cpp src/replay_session.cpp
  PUBLIC_DEPS exoservo::session exoservo::datasets exoservo::vision Threads::Threads
  PRIVATE_DEPS fmt::fmt nlohmann_json::nlohmann_json yaml-cpp)
