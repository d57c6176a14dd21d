// The one exception type for a refused scene: names the file, the line where known,
// the element and what is wrong, and says how to fix it.
#pragma once

#include <stdexcept>
#include <string>

#include "snav/sgraph/scene.h"

namespace snav::sgraph {

class SceneError : public std::runtime_error {
 public:
  /// `element` is e.g. "room 3" or "doorway 101" (empty when the whole file is at fault).
  SceneError(SourceLocation where, std::string element, std::string reason, std::string fix = {});

  const SourceLocation& where() const { return where_; }
  const std::string& element() const { return element_; }
  const std::string& reason() const { return reason_; }
  const std::string& fix() const { return fix_; }

 private:
  SourceLocation where_;
  std::string element_, reason_, fix_;
};

}  // namespace snav::sgraph
