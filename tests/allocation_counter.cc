#include "allocation_counter.h"

#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <new>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SNAV_NO_COUNTING 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define SNAV_NO_COUNTING 1
#endif

namespace snav::test {
namespace {
std::atomic<bool> on{false};
std::atomic<std::size_t> count{0}, live{0}, peak{0};
}  // namespace

#ifdef SNAV_NO_COUNTING
bool allocations_counted() { return false; }
#else
bool allocations_counted() { return true; }

namespace {
void* allocate(std::size_t n) {
  void* p = std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  if (on.load(std::memory_order_relaxed)) {
    count.fetch_add(1, std::memory_order_relaxed);
    const std::size_t now = live.fetch_add(malloc_usable_size(p)) + malloc_usable_size(p);
    std::size_t was = peak.load();
    while (now > was && !peak.compare_exchange_weak(was, now)) {
    }
  }
  return p;
}
void release(void* p) {
  if (!p) return;
  // Bytes freed that were allocated before counting began are not subtracted below zero.
  if (on.load(std::memory_order_relaxed)) {
    const std::size_t n = malloc_usable_size(p);
    std::size_t was = live.load();
    while (!live.compare_exchange_weak(was, was > n ? was - n : 0)) {
    }
  }
  std::free(p);
}
}  // namespace
#endif

Allocations count_allocations(const std::function<void()>& f) {
  count = 0;
  live = 0;
  peak = 0;
  on = true;
  try {
    f();
  } catch (...) {
    on = false;
    throw;
  }
  on = false;
  return {count.load(), peak.load()};
}

}  // namespace snav::test

#ifndef SNAV_NO_COUNTING
void* operator new(std::size_t n) { return snav::test::allocate(n); }
void* operator new[](std::size_t n) { return snav::test::allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return snav::test::allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return snav::test::allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { snav::test::release(p); }
void operator delete[](void* p) noexcept { snav::test::release(p); }
void operator delete(void* p, std::size_t) noexcept { snav::test::release(p); }
void operator delete[](void* p, std::size_t) noexcept { snav::test::release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { snav::test::release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { snav::test::release(p); }
#endif
