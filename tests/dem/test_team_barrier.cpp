// TeamBarrier (team_barrier.hpp): what a thread wrote before it arrived is
// seen by the threads it let through, and no thread passes before the
// threads it waits for have arrived. The checks are exact (every thread
// compares every value written by the others in every round): a missing or
// early wait shows as a stale value. (A wrong memory order would too, on a
// machine that reorders stores; x86 does not, so there these tests check
// the waits, not the orders.) The threads write plain (non-atomic) data, as
// the engine's loops do.
#include "impact/dem/team_barrier.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace impact::dem {
namespace {

// `rounds` rounds in a team of `team` threads: each thread writes its value
// for the round, waits, checks every other thread's value, waits again
// (so that no value is overwritten while being read). Returns the stale
// values seen.
int stale_values_after_wait(TeamBarrier& barrier, int team, int rounds) {
  std::vector<long> value(static_cast<std::size_t>(team), -1);
  std::atomic<int> stale{0};
#pragma omp parallel num_threads(team)
  {
#pragma omp single
    barrier.reset();
    const int t = omp_get_thread_num(), size = omp_get_num_threads();
    for (int round = 0; round < rounds; ++round) {
      value[static_cast<std::size_t>(t)] = 1000L * round + t;
      barrier.wait();
      for (int u = 0; u < size; ++u) {
        if (value[static_cast<std::size_t>(u)] != 1000L * round + u) ++stale;
      }
      barrier.wait();
    }
  }
  return stale.load();
}

TEST(TeamBarrier, WaitShowsEveryThreadsWritesToAll) {
  for (const int team : {1, 2, 3, 4}) {
    TeamBarrier barrier(team);
    EXPECT_EQ(stale_values_after_wait(barrier, team, 500), 0) << "team " << team;
  }
}

// Teams of several sizes on one barrier, one after the other (reset()
// levels the counts; without it the next team would hang), and a team
// larger than the barrier was made for (4: an OpenMP barrier then). Three
// threads on the 2 cores of CI are more threads than cores: the waits must
// yield, or this takes minutes.
TEST(TeamBarrier, TeamsOfOtherSizesAndMoreThreadsThanCores) {
  TeamBarrier barrier(3);
  for (const int team : {3, 2, 3, 1, 4}) {
    EXPECT_EQ(stale_values_after_wait(barrier, team, 500), 0) << "team " << team;
  }
}

// arrive() does not wait; wait_for_earlier() waits for the threads before
// the caller only, wait_for_others() for all the others. First the last
// thread holds back its arrival until the first thread is through
// wait_for_earlier (so that one waiting for it too fails the test instead
// of hanging: the hold-back gives up after 5 s); then the first thread
// arrives late (after 50 ms), and the others, through wait_for_earlier,
// must see what it wrote before.
TEST(TeamBarrier, OneWayWaitsWaitForTheRightThreads) {
  constexpr int kTeam = 3;
  TeamBarrier barrier(kTeam);
  std::vector<long> value(kTeam, -1);
  std::atomic<bool> first_through{false}, last_arrived{false};
  bool last_held_back = false, first_saw_last = false;
  int stale = 0, team = 0;
#pragma omp parallel num_threads(kTeam)
  {
    const int t = omp_get_thread_num();
    if (t == 0) team = omp_get_num_threads();
    // 1: the last thread late
    if (t == kTeam - 1) {
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
      while (!first_through && std::chrono::steady_clock::now() < give_up) {
        std::this_thread::yield();
      }
      last_held_back = first_through;
      last_arrived = true;
    }
    value[static_cast<std::size_t>(t)] = 10 + t;
    barrier.arrive();
    barrier.wait_for_earlier();
    if (t == 0) first_through = true;
    barrier.wait_for_others();
    if (t == 0) first_saw_last = last_arrived;
    for (int u = 0; u < kTeam; ++u) {
      if (value[static_cast<std::size_t>(u)] != 10 + u) {
#pragma omp atomic
        ++stale;
      }
    }
    barrier.wait();
    // 2: the first thread late
    if (t == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    value[static_cast<std::size_t>(t)] = 20 + t;
    barrier.arrive();
    barrier.wait_for_earlier();
    for (int u = 0; u < t; ++u) {
      if (value[static_cast<std::size_t>(u)] != 20 + u) {
#pragma omp atomic
        ++stale;
      }
    }
  }
  ASSERT_EQ(team, kTeam) << "OpenMP gave fewer threads than asked for";
  EXPECT_TRUE(last_held_back) << "wait_for_earlier waited for a later thread";
  EXPECT_TRUE(first_saw_last) << "wait_for_others did not wait for the last thread";
  EXPECT_EQ(stale, 0);
}

// wait_for_later waits for the threads after the caller only, and
// earlier_arrived reports, without waiting, whether those before it have
// arrived (the engine's pair loop and per-sphere pass use them).
TEST(TeamBarrier, LaterWaitsAndTheTestOfEarlierArrivals) {
  constexpr int kTeam = 3;
  TeamBarrier barrier(kTeam);
  std::vector<long> value(kTeam, -1);
  std::atomic<bool> middle_through{false}, last_tested{false};
  bool first_held_back = false, last_saw_early = false, last_saw_all = false;
  int stale = 0, team = 0;
#pragma omp parallel num_threads(kTeam)
  {
    const int t = omp_get_thread_num();
    if (t == 0) team = omp_get_num_threads();
    // The first thread late, until the middle one is through its
    // wait_for_later (which must not wait for it) and the last one has
    // tested earlier_arrived (which must say false).
    if (t == 0) {
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
      while (!(middle_through && last_tested) && std::chrono::steady_clock::now() < give_up) {
        std::this_thread::yield();
      }
      first_held_back = middle_through && last_tested;
    }
    value[static_cast<std::size_t>(t)] = 30 + t;
    barrier.arrive();
    if (t == kTeam - 1) {
      last_saw_early = barrier.earlier_arrived();
      last_tested = true;
    }
    barrier.wait_for_later();
    if (t == 1) middle_through = true;
    for (int u = t + 1; u < kTeam; ++u) {
      if (value[static_cast<std::size_t>(u)] != 30 + u) {
#pragma omp atomic
        ++stale;
      }
    }
    if (t == kTeam - 1) {
      while (!barrier.earlier_arrived()) std::this_thread::yield();
      last_saw_all = value[0] == 30 && value[1] == 31;
    }
  }
  ASSERT_EQ(team, kTeam) << "OpenMP gave fewer threads than asked for";
  EXPECT_TRUE(first_held_back) << "wait_for_later waited for an earlier thread";
  EXPECT_FALSE(last_saw_early) << "earlier_arrived said true before the first thread arrived";
  EXPECT_TRUE(last_saw_all) << "earlier_arrived did not show the earlier threads' writes";
  EXPECT_EQ(stale, 0);
}

}  // namespace
}  // namespace impact::dem
