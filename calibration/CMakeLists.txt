# Calibration (issue 12): camera intrinsics from views of a target, the camera-to-robot
# extrinsics and the arm's kinematics. Ceres and OpenCV stay private to it.
find_package(Ceres 2 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
exoservo_add_module(calibration
  SOURCES src/calibration_file.cpp src/chessboard_detection.cpp src/distortion_model.cpp src/extrinsics.cpp src/intrinsics.cpp src/plan.cpp src/tag_grid_detection.cpp
  PUBLIC_DEPS exoservo::kinematics exoservo::vision exoservo::core
  PRIVATE_DEPS Ceres::ceres ${OpenCV_LIBS})
target_include_directories(exoservo_calibration SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
