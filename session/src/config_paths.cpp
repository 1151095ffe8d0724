#include "exoservo/session/config_paths.hpp"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "exoservo/core/error.hpp"

namespace exoservo::session {
namespace fs = std::filesystem;

std::string config_dir() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("EXOSERVO_CONFIG_DIR"); env != nullptr && *env != '\0') {
    candidates.emplace_back(env);
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path().parent_path() / "share" / "exoservo" / "config");
  }
  candidates.emplace_back(EXOSERVO_SOURCE_CONFIG_DIR);
  std::string tried;
  for (const fs::path& dir : candidates) {
    if (fs::is_directory(dir / "robots", ec)) {
      return dir.string();
    }
    tried += "\n  " + dir.string();
  }
  throw InputError("cannot find exoservo's configuration directory; tried:" + tried +
                   "\nset EXOSERVO_CONFIG_DIR to the folder holding robots/, subjects/, ...");
}

std::string resolve_config_file(const std::string& category, const std::string& name_or_path) {
  std::error_code ec;
  if (fs::is_regular_file(name_or_path, ec)) {
    return name_or_path;
  }
  const fs::path shipped = fs::path(config_dir()) / category / (name_or_path + ".yaml");
  if (fs::is_regular_file(shipped, ec)) {
    return shipped.string();
  }
  throw InputError("no file named '" + name_or_path + "' and no shipped " + category + " entry of that name (" +
                   shipped.string() + ")");
}

}  // namespace exoservo::session
