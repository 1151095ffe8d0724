#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "models.hpp"

namespace exoservo::testing {

std::string write_temp_file(const std::string& stem, const std::string& text) {
  static int counter = 0;
  const std::string path =
      ::testing::TempDir() + "/" + stem + "_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

}  // namespace exoservo::testing
