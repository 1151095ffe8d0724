# Shared by the tests and the benchmarks: Orocos KDL as an independent reference implementation
# of the same chain (used only here), and random-state helpers.
find_package(orocos_kdl REQUIRED)
find_package(GTest REQUIRED)
add_library(exoservo_test_support STATIC kdl_reference.cpp temp_file.cpp)
target_include_directories(exoservo_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(exoservo_test_support SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(exoservo_test_support PUBLIC exoservo::kinematics ${orocos_kdl_LIBRARIES} GTest::gtest)
target_compile_definitions(exoservo_test_support PUBLIC EXOSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
exoservo_warnings(exoservo_test_support)
