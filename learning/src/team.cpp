#include "team.hpp"

#include <atomic>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>
#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace tsd::learning::kernels {

namespace {

inline void cpu_relax() {
#if defined(__x86_64__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

inline unsigned get_csr() {
#if defined(__x86_64__)
  return _mm_getcsr();
#else
  return 0;
#endif
}

inline void set_csr([[maybe_unused]] unsigned csr) {
#if defined(__x86_64__)
  _mm_setcsr(csr);
#endif
}

/// One job at a time. `next_` holds the job's number (bits 63–32), its chunk count (31–16) and
/// its next unclaimed chunk (15–0) in one word, so a chunk is claimed against the count of its
/// own job, and a helper that wakes late cannot claim a chunk of a job it did not see
/// published. A job's function and MXCSR are read only once one of its chunks is claimed,
/// which holds the caller (and so the job) until that chunk is done.
class Team {
 public:
  static Team& get() {
    static Team team;
    return team;
  }

  ~Team() {
    stop_.store(true);
    signal_.fetch_add(1);
    signal_.notify_all();
    for (std::thread& t : helpers_) t.join();
  }

  void run(int chunks, int threads, const std::function<void(int)>& fn) {
    std::unique_lock<std::mutex> busy(busy_, std::try_to_lock);
    if (!busy.owns_lock() || threads <= 1 || chunks <= 1 || chunks > 0xFFFF) {
      for (int c = 0; c < chunks; ++c) fn(c);
      return;
    }
    while (static_cast<int>(helpers_.size()) < threads - 1) {
      const int index = static_cast<int>(helpers_.size());
      helpers_.emplace_back([this, index] { help(index); });
    }
    // Publish the job, then its word: a helper that sees the word sees the job.
    fn_.store(&fn, std::memory_order_relaxed);
    wanted_.store(threads - 1, std::memory_order_relaxed);
    csr_.store(get_csr(), std::memory_order_relaxed);
    done_.store(0, std::memory_order_relaxed);
    const std::uint64_t job = ++jobs_;
    next_.store(job << 32 | static_cast<std::uint64_t>(chunks) << 16, std::memory_order_release);
    signal_.fetch_add(1, std::memory_order_release);
    if (sleepers_.load(std::memory_order_acquire) > 0) signal_.notify_all();
    work(job, false);
    // Only chunks a helper has taken are waited for, and they are short.
    for (int spins = 0; done_.load(std::memory_order_acquire) < chunks; ++spins) {
      if (spins < 4096) {
        cpu_relax();
      } else {
        std::this_thread::yield();
      }
    }
  }

 private:
  /// Claims and runs chunks of job `job` until none is left; `helper`: set the job's MXCSR.
  void work(std::uint64_t job, bool helper) {
    std::uint64_t v = next_.load(std::memory_order_acquire);
    for (;;) {
      if ((v >> 32) != job) return;
      const auto chunk = static_cast<int>(v & 0xFFFF);
      if (chunk >= static_cast<int>((v >> 16) & 0xFFFF)) return;
      if (!next_.compare_exchange_weak(v, v + 1, std::memory_order_acq_rel)) continue;
      if (helper) set_csr(csr_.load(std::memory_order_relaxed));
      (*fn_.load(std::memory_order_relaxed))(chunk);
      done_.fetch_add(1, std::memory_order_release);
      v = next_.load(std::memory_order_acquire);
    }
  }

  /// A helper: waits for a job (spinning a while, then asleep), joins it if wanted.
  void help(int index) {
    std::uint32_t seen = signal_.load(std::memory_order_acquire);
    const unsigned own_csr = get_csr();
    for (;;) {
      // A helper that starts after the team was told to stop has already seen the last signal.
      if (stop_.load(std::memory_order_acquire)) return;
      int spins = 0;
      std::uint32_t now = 0;
      while ((now = signal_.load(std::memory_order_acquire)) == seen) {
        if (++spins < 2000) {
          cpu_relax();
          continue;
        }
        sleepers_.fetch_add(1, std::memory_order_acq_rel);
        signal_.wait(seen, std::memory_order_acquire);
        sleepers_.fetch_sub(1, std::memory_order_acq_rel);
        spins = 0;
      }
      seen = now;
      if (stop_.load()) return;
      if (index >= wanted_.load(std::memory_order_relaxed)) continue;
      work(next_.load(std::memory_order_acquire) >> 32, true);
      set_csr(own_csr);
    }
  }

  std::mutex busy_;
  std::vector<std::thread> helpers_;
  std::uint64_t jobs_ = 0;
  std::atomic<std::uint64_t> next_{0};
  std::atomic<std::uint32_t> signal_{0};
  std::atomic<int> sleepers_{0};
  std::atomic<int> done_{0};
  std::atomic<int> wanted_{0};
  std::atomic<unsigned> csr_{0};
  std::atomic<const std::function<void(int)>*> fn_{nullptr};
  std::atomic<bool> stop_{false};
};

}  // namespace

void run_chunks(int chunks, int threads, const std::function<void(int chunk)>& fn) {
  Team::get().run(chunks, threads, fn);
}

}  // namespace tsd::learning::kernels
