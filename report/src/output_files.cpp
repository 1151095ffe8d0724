#include "exoservo/report/output_files.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "exoservo/core/error.hpp"

namespace exoservo::report {
namespace fs = std::filesystem;

void check_new_or_empty(const std::string& dir, const std::string& option) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) {
      throw InputError(option + " " + dir + ": exists and is not a directory");
    }
    if (!fs::is_empty(dir, ec)) {
      throw InputError(option + " " + dir + ": exists and is not empty; nothing was overwritten (choose another folder)");
    }
  }
}

void prepare_output_dir(const std::string& dir) {
  check_new_or_empty(dir, "--out");
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    return;
  }
  fs::create_directories(dir, ec);
  if (ec) {
    throw InputError("--out " + dir + ": cannot create the folder: " + ec.message());
  }
}

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string temporary = path + ".partial-" + std::to_string(getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      std::remove(temporary.c_str());
      throw InputError(path + ": cannot write the file");
    }
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) {
    std::remove(temporary.c_str());
    throw InputError(path + ": cannot move the finished file into place: " + ec.message());
  }
}

void write_files_together(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::string> temporaries;
  const auto remove_all = [&temporaries] {
    for (const std::string& t : temporaries) {
      std::remove(t.c_str());
    }
  };
  for (const auto& [path, content] : files) {
    const std::string temporary = path + ".partial-" + std::to_string(getpid());
    temporaries.push_back(temporary);
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      remove_all();
      throw InputError(path + ": cannot write the file (nothing of this result was written)");
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    fs::rename(temporaries[i], files[i].first, ec);
    if (ec) {
      remove_all();
      for (std::size_t moved = 0; moved < i; ++moved) {  // nothing of this result is left half there
        std::remove(files[moved].first.c_str());
      }
      throw InputError(files[i].first + ": cannot move the finished file into place: " + ec.message() +
                       " (nothing of this result was written)");
    }
  }
}

}  // namespace exoservo::report
