// A campaign's results file: JSON lines, one whole line per finished case, appended with
// one write() and an fsync, so that a kill at any moment loses no finished case and leaves
// at most one cut-off last line, which readers skip.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "snav/eval/case_result.h"
#include "snav/os/output_file.h"

namespace snav::eval {

/// Why `j` is not a result line (empty when it is): the fields every reader relies on must
/// be there and of their types.
std::string result_shape_problem(const nlohmann::json& j);

/// The result lines of `path` by their "case" (a missing file reads as empty). A last line
/// without its newline that is not a result was cut off by a kill: it is dropped and counted
/// in `skipped`. Any other line that is not a result, or nests deeper than any result does,
/// is refused: sgraph::SceneError naming the file, the line and the fix.
std::map<std::string, CaseResult> read_results(const std::string& path,
                                               std::size_t* skipped = nullptr);

/// Appends result lines to a file (created when missing), each durable once append returns.
class ResultAppender {
 public:
  explicit ResultAppender(const std::string& path) : file_(path) {}

  /// Writes `r` as one line and syncs it to disk; throws os::OutputError on failure.
  void append(const CaseResult& r) { file_.append(r.to_json().dump() + "\n"); }

 private:
  os::LineAppender file_;
};

}  // namespace snav::eval
