// The library's settings refuse bad values in their own words ("tracker setting max_speed
// must be ..."), which serve the suites and Python too. A command line user set a flag, not
// a field: each option declares the settings it sets, and a refusal names the flag first.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace snav::cli {

/// Declares that `option` sets the settings a message calls by these phrases (as the
/// library's validation writes them, e.g. "tracker setting max_speed"). Returns `option`.
CLI::Option* sets(CLI::Option* option, const std::vector<std::string>& phrases);

/// `message` with the first phrase of a setting whose flag was given prefixed by the flag:
/// "--max-speed (tracker setting max_speed) must be ...". Unchanged when none appears.
std::string name_flags(const std::string& message);

}  // namespace snav::cli
