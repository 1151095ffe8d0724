// Lists of numbers as options give them (--q-deg 0,10,...), with messages that name the option and the item.
#pragma once

#include <string>
#include <vector>

namespace exoservo::core {

/// Splits "a,b,c" and parses each item as a finite number. Throws InputError naming `option`,
/// the item's position and its text.
std::vector<double> parse_number_list(const std::string& option, const std::string& text);

}  // namespace exoservo::core
