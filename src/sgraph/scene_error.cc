#include "snav/sgraph/scene_error.h"

#include "snav/sgraph/text.h"

namespace snav::sgraph {
namespace {
std::string compose(const SourceLocation& where, const std::string& element,
                    const std::string& reason, const std::string& fix) {
  std::string msg = where.file.empty() ? "<scene>" : where.file;
  if (where.line > 0) msg += ":" + std::to_string(where.line);
  msg += ": ";
  if (!element.empty()) msg += element + ": ";
  msg += reason;
  if (!fix.empty()) msg += " (fix: " + fix + ")";
  // Values quoted from the input reach the terminal: no escape sequence gets through.
  return printable(msg);
}
}  // namespace

SceneError::SceneError(SourceLocation where, std::string element, std::string reason,
                       std::string fix)
    : std::runtime_error(compose(where, element, reason, fix)),
      where_(std::move(where)),
      element_(std::move(element)),
      reason_(std::move(reason)),
      fix_(std::move(fix)) {}

}  // namespace snav::sgraph
