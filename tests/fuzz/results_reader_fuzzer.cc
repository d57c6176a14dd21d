// libFuzzer target: a campaign's results.jsonl, as --resume and merge read it, then every
// reader of results behind them (JUnit, the HTML report, the stress verdicts and summary):
// a line they could not read must be refused by read_results, never reach them.
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "snav/eval/html_report.h"
#include "snav/eval/junit_report.h"
#include "snav/eval/result_store.h"
#include "snav/eval/stress_summary.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/snav_results_fuzz_" + std::to_string(::getpid()) + ".jsonl";
  return snav::fuzz::accept_or_refuse(data, size, [](const std::string& text) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
    std::vector<snav::eval::CaseResult> results;
    for (auto& [id, r] : snav::eval::read_results(path)) {
      results.push_back(r);
      snav::eval::CaseResult::from_json(r.to_json());  // what was read writes back readable
    }
    snav::eval::junit_xml("fuzz", results, {"missing"});
    snav::eval::html_report(results, snav::eval::ReportInfo{});
    for (const snav::eval::CaseResult& r : results) snav::eval::stress_verdict(r);
    snav::eval::stress_summary(results);
  });
}
