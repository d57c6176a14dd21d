// The regression report: one self-contained folder (index.html, inline SVG plots, media/),
// readable offline and in CI artefact viewers.
#pragma once

#include <nlohmann/json.hpp>

#include "snav/eval/case_result.h"
#include <string>
#include <utility>
#include <vector>

namespace snav::eval {

struct ReportInfo {
  std::string suite_name, suite_file, baseline_file;
  nlohmann::json provenance;                                 // versions and host
  std::vector<std::string> missing;                          // cases with no result
  std::vector<std::pair<std::string, std::string>> summary;  // extra figures (stress runs)
};

/// index.html: summary by mode, box plots per mode of path length / optimum, time to goal,
/// cross-track error and planning time, the failed cases with their summary image and video
/// (a result's "media" paths, relative to the report folder), and every case's row with its
/// metrics against the baseline. `results` are in suite order.
std::string html_report(const std::vector<CaseResult>& results, const ReportInfo& info);

}  // namespace snav::eval
