// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A fixed pool of worker threads whose exceptions reach the caller: an
// exception escaping a `std::thread` calls `std::terminate`, so every worker
// catches what it throws and the first one is rethrown after the join.

#ifndef REEB_SKELETON_INTERNAL_RUN_IN_THREADS_H
#define REEB_SKELETON_INTERNAL_RUN_IN_THREADS_H

#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// Calls `work(t, threads)` for t = 0 .. threads-1, t = 0 on the calling
/// thread, the others on new threads; joins them all, then rethrows the
/// exception of the lowest-numbered worker that threw, if any.
template <class Work>
void run_in_threads(int threads, const Work& work)
{
  if(threads <= 1) {
    work(0, 1);
    return;
  }
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threads));
  auto guarded = [&](int t) {
    try {
      work(t, threads);
    } catch(...) {
      errors[std::size_t(t)] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(std::size_t(threads - 1));
  try {
    for(int t = 1; t < threads; ++t) pool.emplace_back(guarded, t);
  } catch(...) {
    // Could not start a thread: finish with the ones we have.
    for(std::thread& th : pool) th.join();
    throw;
  }
  guarded(0);
  for(std::thread& th : pool) th.join();
  for(const std::exception_ptr& e : errors)
    if(e) std::rethrow_exception(e);
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_INTERNAL_RUN_IN_THREADS_H
