// Counts the heap allocations of a piece of code, through a replaced global operator new
// (this test binary only): how a reader's cost grows with its input, told by numbers that
// repeat exactly, where times would not.
#pragma once

#include <cstddef>
#include <functional>

namespace snav::test {

struct Allocations {
  std::size_t count = 0;       // operator new calls
  std::size_t peak_bytes = 0;  // the most bytes live at once, beyond those live before
};

/// False where a sanitizer owns operator new (the counts are then not taken).
bool allocations_counted();

Allocations count_allocations(const std::function<void()>& f);

}  // namespace snav::test
