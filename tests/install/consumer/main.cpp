// A downstream program: loads the installed robot file and evaluates the tool pose.
#include <exoservo/kinematics/forward_kinematics.hpp>
#include <exoservo/kinematics/robot_file.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer ROBOT_FILE\n";
    return 2;
  }
  const auto model = exoservo::kinematics::load_robot_model(argv[1]);
  exoservo::kinematics::Frames frames;
  exoservo::kinematics::forward_kinematics(model, exoservo::core::Vector7::Zero(), frames);
  std::cout << "tool at " << frames.T_base_tool.translation().transpose() << "\n";
  return 0;
}
