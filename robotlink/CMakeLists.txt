find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.66 REQUIRED)
exoservo_add_module(robotlink
  SOURCES src/faulty_channel.cpp src/link_json.cpp src/memory_channel.cpp src/protocol.cpp src/robot_client.cpp src/robot_endpoint.cpp src/udp_socket.cpp
  PUBLIC_DEPS exoservo::core
  PRIVATE_DEPS Boost::headers nlohmann_json::nlohmann_json)
