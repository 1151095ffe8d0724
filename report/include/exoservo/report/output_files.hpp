// Writing a run's files so nothing is overwritten or left half-written.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace exoservo::report {

/// Creates `dir` (and parents). Throws InputError if it exists and is not empty, or cannot be made.
void prepare_output_dir(const std::string& dir);
/// Throws InputError (naming `option`) unless `dir` does not exist or is an empty folder; creates
/// nothing.
void check_new_or_empty(const std::string& dir, const std::string& option);

/// Writes `content` to a temporary file beside `path`, then renames it over `path`: a reader sees
/// the old file or the whole new one, never a part. Throws InputError on failure.
void write_file_atomically(const std::string& path, const std::string& content);
/// Several files that belong together (a calibration's result and its companions): each written
/// to its temporary beside it first, then all renamed; when one cannot be written, none is left.
void write_files_together(const std::vector<std::pair<std::string, std::string>>& path_and_content);

}  // namespace exoservo::report
