// Work sharing for the engine's parallel loops.
//
// A loop of n independent items (the pair ranges of simulation.hpp) is run
// by the threads of an OpenMP team so that each thread takes one contiguous
// segment of the items, the same one from step to step, sized so that the
// threads finish together. Every kPeriod calls the threads publish how many
// items of their segments they ran and in what time (repeat() included);
// each thread's share of the items then moves kGain of the way towards its
// measured speed over the team's, and a boundary between two segments moves
// only when it would move by more than kHysteresis items. This is the
// dynamic load balancing of domain-decomposition molecular dynamics (Hess,
// Kutzner, van der Spoel & Lindahl 2008, J. Chem. Theory Comput. 4, 435)
// on a one-dimensional split. repeat() runs a second loop over the same
// items with the same segments, so that the data an item's first loop left
// in a core's cache is used there again.
//
// Why not OpenMP's schedules: the cores of a shared machine need not run at
// the same speed while both are busy, so schedule(static) makes the faster
// one wait at every barrier; schedule(dynamic) deals the items round-robin,
// so the spheres one thread moves are read by the other in the next loop and
// every such cache line crosses between cores. On the 2-vCPU machine of the
// README a line takes about 1000 TSC cycles (465 ns) to cross one way:
// dealing 16 pair ranges out one at a time (schedule(dynamic, 1) or
// (static, 1)) made two threads no faster than one, and sphere blocks whose
// data the other thread had used in the pair loop ran 3-6 times slower than
// the others (docs/dem-engine.md, "Measured"). For the same reason the
// threads share nothing while a split holds: no atomic counter, no stealing
// (a version that let a thread take a neighbour's last items cost two line
// transfers per loop to check), and the timings are read once per kPeriod
// calls.
//
// Which thread runs an item never changes a result as long as the items
// write disjoint data (as the engine's loops do), so trajectories stay
// bitwise the same for any number of threads. Only the speed depends on the
// timings.
#pragma once

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <memory>
#include <utility>

namespace impact::dem {

class WorkSharing {
 public:
  // Balances teams of exactly max_threads threads. Any other team (OpenMP
  // may give fewer threads than asked for: OMP_DYNAMIC, a thread limit,
  // nesting) takes an even split with no state, so that the balanced calls
  // are always made by the same threads and their call counts agree.
  explicit WorkSharing(int max_threads = 1) { resize(max_threads); }
  WorkSharing(const WorkSharing& other) : WorkSharing(other.size_) {}
  WorkSharing& operator=(const WorkSharing& other) {
    if (this != &other) resize(other.size_);
    return *this;
  }
  void resize(int max_threads) {
    size_ = max_threads > 1 ? max_threads : 1;
    threads_ = std::make_unique<Thread[]>(static_cast<std::size_t>(size_));
  }

  // Runs body(k) once for every k in [0, n) across the calling team; every
  // thread of the team must call it with the same n (or one thread outside
  // any parallel region), and no thread may start a call before every
  // thread has finished the one before (a barrier between them does it, or
  // waits that order each thread's call after the others' previous ones).
  // No barrier at the end. If the calling thread's segment differs from the
  // one it took last (a for_each of another n or team, or a move of the
  // split), moved() is called first: the thread is about to take items
  // whose data another thread may have been using. (A team of another size
  // than the WorkSharing balances takes a fixed even split and never calls
  // moved(): callers that change the team must order the loops themselves.)
  template <class Body, class Moved>
  void for_each(std::size_t n, Body&& body, Moved&& moved) {
    const int team = omp_get_num_threads(), t = omp_get_thread_num();
    if (run_unshared(n, team, t, body)) return;
    Thread& me = threads_[t];
    ++me.calls;
    if (me.split.n != n || me.split.team != team || (me.calls - 1) % kPeriod == 0) {
      const Split last = me.split;
      split(n, team, t);
      if (last.n != n || last.team != team || last.front != me.split.front ||
          last.back != me.split.back) {
        moved();
      }
    }
    run_own(me, body);
    me.items += me.split.back - me.split.front;
    if (me.calls % kPeriod == 0) {
      me.published = {me.calls, n, team, me.split.share, me.split.front, me.items, me.seconds};
      me.items = 0;
      me.seconds = 0.0;
    }
  }
  template <class Body>
  void for_each(std::size_t n, Body&& body) {
    for_each(n, std::forward<Body>(body), [] {});
  }

  // Runs body(k) once for every k in [0, n) with each thread taking the
  // segment of the last for_each of n items (an even split if there was
  // none), so that a second loop over the same items finds each item's data
  // in the core that ran it in the first. Same rules as for_each.
  template <class Body>
  void repeat(std::size_t n, Body&& body) {
    const int team = omp_get_num_threads(), t = omp_get_thread_num();
    if (run_unshared(n, team, t, body)) return;
    Thread& me = threads_[t];
    keep_split(n, team, t);
    run_own(me, body);  // its time counts with the for_each's
  }

  // The items [front, back) the calling thread takes in repeat(n, ...).
  struct Segment {
    std::size_t front, back;
  };
  Segment repeat_segment(std::size_t n) {
    const int team = omp_get_num_threads(), t = omp_get_thread_num();
    if (!balanced(team)) return even_segment(n, team, t);
    const Split& split = keep_split(n, team, t);
    return {split.front, split.back};
  }

 private:
  static constexpr unsigned kPeriod = 8;
  static constexpr double kGain = 0.2;
  static constexpr double kHysteresis = 0.75;
  static constexpr int kMaxTeam = 64;

  // A thread's segment [front, back) of n items in a team of `team`, and
  // its share of the items.
  struct Split {
    std::size_t n = 0;
    int team = 0;
    double share = 0.0;
    std::size_t front = 0, back = 0;
  };
  // What a thread published at its call number `call`: its share and
  // segment front, and the items and seconds of its own segments since it
  // last published.
  struct Record {
    unsigned call = 0;
    std::size_t n = 0;
    int team = 0;
    double share = 0.0;
    std::size_t front = 0, items = 0;
    double seconds = 0.0;
  };
  struct alignas(64) Thread {
    unsigned calls = 0;  // balanced for_each calls so far
    Split split;
    std::size_t items = 0;  // since the last record
    double seconds = 0.0;
    Record published;
  };

  // A team of one runs the loop alone; a team of another size than this
  // WorkSharing balances, an even split of contiguous segments. True if it
  // did either.
  template <class Body>
  bool run_unshared(std::size_t n, int team, int t, Body& body) {
    if (balanced(team)) return false;
    const Segment even = even_segment(n, team, t);
    for (std::size_t k = even.front; k < even.back; ++k) body(k);
    return true;
  }
  bool balanced(int team) const { return team > 1 && team == size_ && team <= kMaxTeam; }
  static Segment even_segment(std::size_t n, int team, int t) {
    const auto size = static_cast<std::size_t>(team);
    return {n * static_cast<std::size_t>(t) / size, n * static_cast<std::size_t>(t + 1) / size};
  }

  // Thread t's split of the last for_each of n items in a team of `team`,
  // or if there was none an even one.
  const Split& keep_split(std::size_t n, int team, int t) {
    Split& split = threads_[t].split;
    if (split.n != n || split.team != team) {
      const Segment even = even_segment(n, team, t);
      split = Split{n, team, 1.0 / team, even.front, even.back};
    }
    return split;
  }

  template <class Body>
  void run_own(Thread& me, Body& body) {
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t k = me.split.front; k < me.split.back; ++k) body(k);
    me.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  // Thread t's new split of n items, from every thread's record of the call
  // before this one if each has one with this n and team, else an even split.
  // Every balanced call is made by the same size_ threads, so their call
  // counts agree and such records come from one call, and every thread
  // reads the same: the segments tile [0, n). The records are read only in the
  // call after one that published them: a split forced in another call (a
  // new n) could meet a faster thread publishing its record of that call.
  void split(std::size_t n, int team, int t) {
    Thread& me = threads_[t];
    const Record* previous[kMaxTeam];
    bool valid = (me.calls - 1) % kPeriod == 0;
    double speed_sum = 0.0;
    for (int u = 0; u < team && valid; ++u) {
      const Record& r = threads_[u].published;
      previous[u] = &r;
      valid =
          r.call == me.calls - 1 && r.n == n && r.team == team && r.seconds > 0.0 && r.items > 0;
      if (valid) speed_sum += static_cast<double>(r.items) / r.seconds;
    }
    double shares[kMaxTeam];
    if (valid) {
      double total = 0.0;
      for (int u = 0; u < team; ++u) {
        const Record& r = *previous[u];
        const double ideal = static_cast<double>(r.items) / r.seconds / speed_sum;
        shares[u] = std::max(r.share + kGain * (ideal - r.share), 0.25 / team);
        total += shares[u];
      }
      for (int u = 0; u < team; ++u) shares[u] /= total;
    } else {
      for (int u = 0; u < team; ++u) shares[u] = 1.0 / team;
    }
    // The front of thread u's segment.
    const auto boundary = [&](int u) -> std::size_t {
      if (u == 0) return 0;
      if (u == team) return n;
      if (!valid) return even_segment(n, team, u).front;
      double before = 0.0;
      for (int v = 0; v < u; ++v) before += shares[v];
      const double desired = before * static_cast<double>(n);
      const std::size_t kept = previous[u]->front;
      if (std::abs(desired - static_cast<double>(kept)) <= kHysteresis) return kept;
      return std::min(n, static_cast<std::size_t>(std::llround(desired)));
    };
    // Monotone even where rounding and hysteresis disagree.
    std::size_t front = 0, back = 0;
    for (int u = 0; u <= t; ++u) {
      front = std::max(front, boundary(u));
      back = std::max(front, boundary(u + 1));
      if (u < t) front = back;
    }
    me.split = Split{n, team, shares[t], front, back};
    me.items = 0;
    me.seconds = 0.0;
  }

  int size_ = 1;
  std::unique_ptr<Thread[]> threads_;
};

}  // namespace impact::dem
