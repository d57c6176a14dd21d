#include "snav/eval/case_fingerprint.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "snav/os/input_file.h"

namespace snav::eval {

nlohmann::json case_inputs_json(const SuiteCase& c) {
  nlohmann::json doors = nlohmann::json::array();
  for (const sim::DoorEvent& d : c.doors)
    doors.push_back(
        {{"door", d.door}, {"time", d.time}, {"closed", d.closed}, {"within", d.within}});
  nlohmann::json bounds = nlohmann::json::object();
  for (const auto& [metric, b] : c.bounds)
    bounds[metric] = {{"min", b.min ? nlohmann::json(*b.min) : nlohmann::json()},
                      {"max", b.max ? nlohmann::json(*b.max) : nlohmann::json()}};
  nlohmann::json tolerances = nlohmann::json::object();
  for (const auto& [metric, t] : c.tolerances) tolerances[metric] = {t.abs, t.rel};
  return {{"from", c.from},
          {"to", c.to},
          {"mode", planner::to_string(c.mode)},
          {"planner", c.planner},
          {"iterations", c.iterations},
          {"time_budget", c.time_budget},
          {"seed", c.seed},
          {"max_time", c.max_time},
          {"expect_status", c.expect_status ? sim::to_string(*c.expect_status) : "Error"},
          {"block", c.block},
          {"doors", doors},
          {"replan", c.replan},
          {"bounds", bounds},
          {"tolerances", tolerances}};
}

std::string digest(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char ch : bytes) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::string CaseFingerprinter::file_digest(const std::string& path) {
  if (path.empty()) return "default";
  auto it = files_.find(path);
  if (it == files_.end())
    it = files_.emplace(path, digest(os::read_input_file(path, "input"))).first;
  return it->second;
}

std::string CaseFingerprinter::operator()(const SuiteCase& c) {
  nlohmann::json all = {{"case", case_inputs_json(c)},
                        {"scene", file_digest(c.scene)},
                        {"robot", file_digest(c.robot)},
                        {"context", context_}};
  // Only when set, so that the fingerprints of cases without them stay as they were.
  if (!c.path.empty()) all["path"] = file_digest(c.path);
  if (!c.trajectory.empty()) all["trajectory"] = c.trajectory;
  if (companions_ && !c.robot.empty())
    for (const std::string& f : companions_(c.robot)) {
      std::error_code ec;
      if (std::filesystem::exists(f, ec)) all["robot_files"][f] = file_digest(f);
    }
  return digest(all.dump());
}

}  // namespace snav::eval
