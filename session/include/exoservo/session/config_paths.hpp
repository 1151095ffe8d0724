// Where the shipped configuration lives: $EXOSERVO_CONFIG_DIR, else the install's
// share/exoservo/config next to the binary, else the source tree the binary was built from.
#pragma once

#include <string>

namespace exoservo::session {

/// The configuration directory; throws InputError naming every place tried when none exists.
std::string config_dir();

/// `name_or_path` if it names an existing file, else <config_dir>/<category>/<name_or_path>.yaml.
/// Throws InputError when neither exists.
std::string resolve_config_file(const std::string& category, const std::string& name_or_path);

}  // namespace exoservo::session
