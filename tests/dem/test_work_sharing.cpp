// WorkSharing (work_sharing.hpp): every item runs exactly once per loop
// whatever the team and the timings, repeat() gives each thread the segment
// of the last loop, and the split follows the threads' speeds. These are
// exact checks (counts), except the adaptation test, whose bound is loose
// (see there).
#include "impact/dem/work_sharing.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <tuple>
#include <vector>

namespace impact::dem {
namespace {

// Runs `loops` for_each calls (each followed by a repeat() when
// with_repeat) of n items (n varying from call to call when vary_n) on
// `work` in one team of `team` threads, a barrier between calls, thread
// `slow` taking 20 us per item, and returns how often each item ran in each
// call.
std::vector<std::vector<int>> run_loops(WorkSharing& work, int team, int loops, std::size_t n,
                                        bool vary_n, int slow = -1, bool with_repeat = false) {
  std::vector<std::vector<int>> runs(static_cast<std::size_t>(loops));
#pragma omp parallel num_threads(team)
  for (int call = 0; call < loops; ++call) {
    const std::size_t items = vary_n ? n + static_cast<std::size_t>(call % 3) : n;
#pragma omp single
    runs[static_cast<std::size_t>(call)].assign(items, 0);
    std::vector<int>& count = runs[static_cast<std::size_t>(call)];
    const auto body = [&](std::size_t k) {
      if (omp_get_thread_num() == slow) std::this_thread::sleep_for(std::chrono::microseconds(20));
#pragma omp atomic
      ++count[k];
    };
    work.for_each(items, body);
#pragma omp barrier
    if (with_repeat) {
      work.repeat(items, body);
#pragma omp barrier
    }
  }
  return runs;
}

std::vector<std::vector<int>> run_loops(int team, int loops, std::size_t n, bool vary_n) {
  WorkSharing work(team);
  return run_loops(work, team, loops, n, vary_n);
}

TEST(WorkSharing, EveryItemRunsOncePerLoop) {
  for (const int team : {1, 2, 3, 4}) {
    for (const bool vary_n : {false, true}) {
      const auto runs = run_loops(team, 40, 32, vary_n);
      for (const auto& count : runs) {
        for (const int c : count) ASSERT_EQ(c, 1) << "team " << team << " vary_n " << vary_n;
      }
    }
  }
}

// A team of another size than the one balanced (OpenMP may give fewer
// threads than asked for) between balanced calls: first a team of 3 with a
// slow thread, so that the split is uneven, then 2, then 3 again. The
// balanced state must stay the same on all threads (a version keeping a
// count of calls per thread ran items twice or never after the team of 2).
TEST(WorkSharing, TeamSizeChangesKeepEveryItemOncePerLoop) {
  WorkSharing work(3);
  for (const auto& [team, loops, slow] :
       {std::tuple{3, 40, 2}, std::tuple{2, 5, -1}, std::tuple{3, 24, -1}, std::tuple{2, 3, 1},
        std::tuple{3, 17, 0}}) {
    const auto runs = run_loops(work, team, loops, 32, false, slow, true);
    for (const auto& count : runs) {
      for (const int c : count) ASSERT_EQ(c, 2) << "team " << team;  // for_each + repeat
    }
  }
}

TEST(WorkSharing, FewerItemsThanThreadsAndNoItems) {
  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{2}}) {
    const auto runs = run_loops(4, 10, n, false);
    for (const auto& count : runs) {
      for (const int c : count) ASSERT_EQ(c, 1) << "n " << n;
    }
  }
}

// repeat() after a for_each of the same n: each item once, on the thread
// that had it in the for_each, in one contiguous segment per thread.
TEST(WorkSharing, RepeatGivesEachThreadItsLastSegment) {
  constexpr std::size_t n = 32;
  WorkSharing work(2);
  std::vector<int> first(n, -1), second(n, -1);
  std::vector<int> repeats(n, 0);
  bool interleaved = false;
#pragma omp parallel num_threads(2)
  for (int call = 0; call < 20; ++call) {
    work.for_each(n, [&](std::size_t k) { first[k] = omp_get_thread_num(); });
#pragma omp barrier
    work.repeat(n, [&](std::size_t k) {
      second[k] = omp_get_thread_num();
#pragma omp atomic
      ++repeats[k];
    });
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t k = 0; k < n; ++k) {
        EXPECT_EQ(repeats[k], call + 1);
        // A thread's segment is contiguous: thread 0 ran a prefix.
        if (k > 0 && second[k] < second[k - 1]) interleaved = true;
      }
    }
  }
  EXPECT_FALSE(interleaved);
  for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(first[k], second[k]) << "item " << k;
}

// A thread that takes 0.1 ms per item against one that takes none: after
// enough loops the slow thread's segment (what it runs in repeat()) must
// have shrunk well below half. The split moves every kPeriod = 8 calls by
// kGain = 0.2 of the gap to the measured speeds, so after 160 calls (20
// moves) the slow share is 0.8^20 ~ 1% of its start above its floor of 1/8
// (4 items); the bound 8 of 32 leaves room for scheduling noise short of
// stopping the fast thread for milliseconds at a time.
TEST(WorkSharing, SplitFollowsTheThreadsSpeeds) {
  if (omp_get_max_threads() < 2) GTEST_SKIP() << "needs two OpenMP threads";
  constexpr std::size_t n = 32;
  WorkSharing work(2);
  std::size_t slow_segment = 0;
  bool segment_reported = true;
#pragma omp parallel num_threads(2)
  {
    for (int call = 0; call < 160; ++call) {
      work.for_each(n, [&](std::size_t) {
        if (omp_get_thread_num() == 1) std::this_thread::sleep_for(std::chrono::microseconds(100));
      });
#pragma omp barrier
    }
    std::size_t mine = 0, first = n, end = 0;
    work.repeat(n, [&](std::size_t k) {
      ++mine;
      first = std::min(first, k);
      end = std::max(end, k + 1);
    });
    // repeat_segment names the segment repeat() ran (the engine's per-sphere
    // pass relies on it to know which spheres other threads' ranges reach).
    const WorkSharing::Segment segment = work.repeat_segment(n);
    if (mine > 0 && (segment.front != first || segment.back != end)) {
#pragma omp atomic write
      segment_reported = false;
    }
    if (omp_get_thread_num() == 1) slow_segment = mine;
  }
  EXPECT_LT(slow_segment, 8u);
  EXPECT_TRUE(segment_reported);
}

// for_each calls moved() before the body exactly when the calling thread's
// segment differs from its last one (the engine then waits for the other
// threads, whose spheres the new segment may hold): counted against the
// segments seen, as the split follows a slow thread.
TEST(WorkSharing, MovedIsCalledWhenTheSegmentChanges) {
  if (omp_get_max_threads() < 2) GTEST_SKIP() << "needs two OpenMP threads";
  constexpr std::size_t n = 32;
  WorkSharing work(2);
  int moved_calls[2] = {0, 0}, changes[2] = {0, 0}, early[2] = {0, 0};
#pragma omp parallel num_threads(2)
  {
    const int t = omp_get_thread_num();
    WorkSharing::Segment last{n + 1, n + 1};  // none yet: the first call moves
    for (int call = 0; call < 160; ++call) {
      bool moved = false, ran = false;
      work.for_each(
          n,
          [&](std::size_t) {
            ran = true;
            if (t == 1) std::this_thread::sleep_for(std::chrono::microseconds(100));
          },
          [&] {
            if (ran) ++early[t];  // moved() after the body started
            moved = true;
          });
      const WorkSharing::Segment now = work.repeat_segment(n);
      if (now.front != last.front || now.back != last.back) ++changes[t];
      if (moved) ++moved_calls[t];
      last = now;
#pragma omp barrier
    }
  }
  for (int t = 0; t < 2; ++t) {
    EXPECT_GT(changes[t], 1) << "thread " << t << ": the split never moved";
    EXPECT_EQ(moved_calls[t], changes[t]) << "thread " << t;
    EXPECT_EQ(early[t], 0) << "thread " << t;
  }
}

}  // namespace
}  // namespace impact::dem
