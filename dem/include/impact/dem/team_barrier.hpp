// A barrier for the threads of an OpenMP team, cheaper than OpenMP's own
// where crossing between cores is what a barrier costs.
//
// Each thread counts its arrivals in a cache line of its own, and waits
// until every other thread of the team has counted as many. A thread thus
// writes only its own line and reads the others': on two cores one barrier
// costs one cache-line transfer each way, made at the same time, where a
// barrier on one shared counter (GNU libgomp's) costs an atomic update of
// the counter by every thread in turn and then the release flag. On the
// 2-vCPU machine of the README a line takes about 1000 TSC cycles to cross
// one way; an OpenMP barrier there costs about 3000 (docs/dem-engine.md,
// "Measured"). For two threads this is the dissemination barrier of
// Hensgen, Finkel & Manber (1988, Int. J. Parallel Program. 17, 1; see
// Mellor-Crummey & Scott 1991, ACM Trans. Comput. Syst. 9, 21); for more it
// is its all-to-all form (every thread reads every other's line, not
// log2(n) of them), which suits the engine's small teams.
//
// Besides the barrier (wait), a thread may count an arrival without waiting
// (arrive) and wait later: for all the others (wait_for_others), so that
// the wait costs nothing if they arrived long before, or only for the
// threads before it in the team (wait_for_earlier) or after it
// (wait_for_later), for a one-way dependency, as when each thread needs
// results of the threads before it but none of those after; or test
// without waiting whether the threads before it have arrived
// (earlier_arrived), to do other work meanwhile.
//
// A waiting thread spins (with the CPU's pause hint) and, after
// kSpinsBeforeYield turns (kSpinsBeforeYieldOversubscribed in a team larger
// than the machine's processors), yields its core each turn, so that more
// threads than cores (a machine running several test processes) slow a run
// down without stalling it.
//
// The release store of an arrival and the acquire loads of the waits order
// memory as a barrier must: what a thread wrote before wait() is seen by
// every thread after its wait(), and what it read before cannot be changed
// under it by a write made after another thread's wait().
#pragma once

#include <omp.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace impact::dem {

class TeamBarrier {
 public:
  // For teams of up to max_threads threads; a larger team waits at an
  // OpenMP barrier instead.
  explicit TeamBarrier(int max_threads = 1) { resize(max_threads); }
  TeamBarrier(const TeamBarrier& other) : TeamBarrier(other.size_) {}
  TeamBarrier& operator=(const TeamBarrier& other) {
    if (this != &other) resize(other.size_);
    return *this;
  }
  void resize(int max_threads) {
    size_ = max_threads > 1 ? max_threads : 1;
    slots_ = std::make_unique<Slot[]>(static_cast<std::size_t>(size_));
    processors_ = omp_get_num_procs();
  }

  // Zeroes the arrival counts, so that a new team's counts start level.
  // Called while no thread waits, ordered before the team's first wait
  // (before the parallel region, or by one thread followed by an OpenMP
  // barrier).
  void reset() {
    for (int t = 0; t < size_; ++t) slots_[t].arrivals.store(0, std::memory_order_relaxed);
  }

  // Returns once every thread of the calling team has arrived (wait() or
  // arrive()) as many times as the caller, counting this call; outside a
  // parallel region (a team of one), at once.
  void wait() {
    if (count_arrival()) wait_for(Among::kOthers);
  }

  // Counts an arrival of the calling thread and returns at once. (In a team
  // larger than max_threads: an OpenMP barrier.)
  void arrive() { count_arrival(); }

  // Return once every other thread of the team (wait_for_others), or every
  // thread before the caller (wait_for_earlier), has arrived as many times
  // as the caller has.
  void wait_for_others() { wait_for(Among::kOthers); }
  void wait_for_earlier() { wait_for(Among::kEarlier); }
  void wait_for_later() { wait_for(Among::kLater); }

  // Whether every thread before the caller has arrived as many times as the
  // caller has, without waiting (true in a team of one).
  bool earlier_arrived() const {
    const int team = omp_get_num_threads();
    if (team == 1 || team > size_) return true;
    const int t = omp_get_thread_num();
    const std::uint64_t count = slots_[t].arrivals.load(std::memory_order_relaxed);
    for (int u = 0; u < t; ++u) {
      if (slots_[u].arrivals.load(std::memory_order_acquire) < count) return false;
    }
    return true;
  }

 private:
  // About 40 us of spinning on the machine of the README (a pause takes 42
  // cycles there): ten times longer than the threads of a balanced DEM step
  // wait for each other, far shorter than a scheduler's time slice.
  static constexpr unsigned kSpinsBeforeYield = 2048;
  static constexpr unsigned kSpinsBeforeYieldOversubscribed = 64;

  enum class Among { kOthers, kEarlier, kLater };
  void wait_for(Among among) {
    const int team = omp_get_num_threads();
    if (team == 1 || team > size_) return;
    const int t = omp_get_thread_num();
    const std::uint64_t count = slots_[t].arrivals.load(std::memory_order_relaxed);
    const int from = among == Among::kLater ? t + 1 : 0;
    const int to = among == Among::kEarlier ? t : team;
    for (int u = from; u < to; ++u) {
      if (u != t) wait_until(u, count);
    }
  }

  // Counts the calling thread's arrival; false if there is nothing to wait
  // for after it: a team of one, or one larger than max_threads, which has
  // just passed an OpenMP barrier instead.
  bool count_arrival() {
    const int team = omp_get_num_threads();
    if (team == 1) return false;
    if (team > size_) {
#pragma omp barrier
      return false;
    }
    std::atomic<std::uint64_t>& mine = slots_[omp_get_thread_num()].arrivals;
    mine.store(mine.load(std::memory_order_relaxed) + 1, std::memory_order_release);
    return true;
  }

  void wait_until(int u, std::uint64_t count) const {
    const std::atomic<std::uint64_t>& theirs = slots_[u].arrivals;
    const unsigned spin_limit =
        omp_get_num_threads() > processors_ ? kSpinsBeforeYieldOversubscribed : kSpinsBeforeYield;
    for (unsigned spins = 0; theirs.load(std::memory_order_acquire) < count; ++spins) {
      if (spins < spin_limit) {
        pause();
      } else {
        std::this_thread::yield();
      }
    }
  }

  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#endif
  }

  // (two lines: some CPUs fetch lines in adjacent pairs)
  struct alignas(128) Slot {
    std::atomic<std::uint64_t> arrivals{0};
  };
  int size_ = 1, processors_ = 1;
  std::unique_ptr<Slot[]> slots_;
};

}  // namespace impact::dem
