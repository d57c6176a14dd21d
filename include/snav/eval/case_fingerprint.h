// What a case's result was computed from, as one short digest: every setting of the case,
// the bytes of its scene and robot files, the campaign's own settings and the software's
// versions. A result whose digest differs from the case's was made from other inputs, so
// --resume runs it again and merge refuses it, instead of reporting a stale verdict.
#pragma once

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "snav/eval/suite.h"

namespace snav::eval {

/// Every field of `c` a run or its verdict depends on (not its id, line or file paths).
nlohmann::json case_inputs_json(const SuiteCase& c);

/// 64-bit FNV-1a of `bytes`, as 16 hex digits. Detects changed inputs; not a defence
/// against a forger.
std::string digest(const std::string& bytes);

class CaseFingerprinter {
 public:
  /// `context` holds what every case of the campaign shares: its settings and the versions
  /// of the software (not the host: a result made elsewhere is as good).
  /// `companions(robot)` names the files beside a robot's URDF that its runs read too (its
  /// profile): those that exist are digested with it.
  explicit CaseFingerprinter(
      nlohmann::json context,
      std::function<std::vector<std::string>(const std::string&)> companions = {})
      : context_(std::move(context)), companions_(std::move(companions)) {}

  /// The digest of the case's inputs; reads each scene and robot file once. Throws
  /// os::InputFileError when one cannot be read.
  std::string operator()(const SuiteCase& c);

 private:
  std::string file_digest(const std::string& path);
  nlohmann::json context_;
  std::function<std::vector<std::string>(const std::string&)> companions_;
  std::map<std::string, std::string> files_;
};

}  // namespace snav::eval
