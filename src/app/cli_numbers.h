// cli_numbers.h — "1.5,2,-3" command-line values, with errors that name the option.
#pragma once

#include <string>
#include <vector>

namespace pv::app {

// Comma-separated numbers; throws std::invalid_argument naming `what` and the bad item.
std::vector<float> parse_numbers(const std::string& text, const char* what);

}  // namespace pv::app
