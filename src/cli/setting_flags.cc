#include "setting_flags.h"

#include <cctype>
#include <utility>

namespace snav::cli {
namespace {

// Phrase and option, in declaration order. Filled once while the commands are declared.
std::vector<std::pair<std::string, const CLI::Option*>>& registry() {
  static std::vector<std::pair<std::string, const CLI::Option*>> r;
  return r;
}

}  // namespace

CLI::Option* sets(CLI::Option* option, const std::vector<std::string>& phrases) {
  for (const std::string& p : phrases) registry().emplace_back(p, option);
  return option;
}

std::string name_flags(const std::string& message) {
  // The phrase that comes first in the message is the setting it refuses. Only a flag the
  // command line gave: the same setting from a suite file is the file's to name.
  std::size_t best = std::string::npos;
  const std::pair<std::string, const CLI::Option*>* hit = nullptr;
  for (const auto& entry : registry()) {
    if (entry.second->count() == 0) continue;
    const std::size_t at = message.find(entry.first);
    // A whole phrase: "max_time" must not match inside "max_time_x".
    const std::size_t end = at + entry.first.size();
    if (at == std::string::npos ||
        (end < message.size() &&
         (std::isalnum(static_cast<unsigned char>(message[end])) || message[end] == '_')))
      continue;
    if (at < best) {
      best = at;
      hit = &entry;
    }
  }
  if (!hit) return message;
  return message.substr(0, best) + "--" + hit->second->get_lnames().at(0) + " (" + hit->first +
         ")" + message.substr(best + hit->first.size());
}

}  // namespace snav::cli
