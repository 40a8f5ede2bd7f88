#pragma once
/// @file latency_histogram.hpp
/// A fixed-size histogram of durations in nanoseconds, written by one
/// real-time thread and read at any time by others.
///
/// Contract
/// - One writer thread calls add(); it never allocates, locks or blocks
///   (a few relaxed atomic loads and stores). Any thread may read.
/// - Buckets are log-linear: exact below 64 ns, then 32 buckets per power
///   of two, so a percentile is within 1/32 (about 3%) of the true value,
///   up to 2^40 ns (18 min); longer durations land in the last bucket.
///   min, max, count and sum are exact.
/// - Readers see counters updated with relaxed ordering: a snapshot taken
///   while the writer runs may be off by the samples in flight; one taken
///   after the writer has stopped (joined) is exact.

#include <array>
#include <atomic>
#include <cstdint>
#include <limits>

namespace ganglion {

class LatencyHistogram {
 public:
  static constexpr int kSubBuckets = 32;  // per power of two
  static constexpr int kExactBelow = 64;  // ns
  static constexpr int kMaxExponent = 40;
  static constexpr int kBuckets = kExactBelow + (kMaxExponent - 6) * kSubBuckets;

  /// Writer: records one duration (negative values count as 0).
  void add(std::int64_t ns) noexcept {
    const std::uint64_t v = ns < 0 ? 0 : static_cast<std::uint64_t>(ns);
    bump(counts_[bucket_of(v)]);
    bump(count_);
    sum_.store(sum_.load(std::memory_order_relaxed) + v, std::memory_order_relaxed);
    if (v > max_.load(std::memory_order_relaxed)) max_.store(v, std::memory_order_relaxed);
    if (v < min_.load(std::memory_order_relaxed)) min_.store(v, std::memory_order_relaxed);
  }

  std::uint64_t count() const noexcept { return count_.load(std::memory_order_relaxed); }
  /// Largest sample, ns (0 if none).
  std::uint64_t max() const noexcept { return max_.load(std::memory_order_relaxed); }
  /// Smallest sample, ns (0 if none).
  std::uint64_t min() const noexcept {
    return count() == 0 ? 0 : min_.load(std::memory_order_relaxed);
  }
  /// Mean, ns.
  double mean() const noexcept {
    const auto n = count();
    return n == 0 ? 0.0 : static_cast<double>(sum_.load(std::memory_order_relaxed)) / n;
  }
  /// The q-quantile (0 <= q <= 1), ns: the upper edge of the bucket where
  /// the cumulative count reaches q, capped at max(). 0 if empty.
  std::uint64_t percentile(double q) const noexcept {
    const std::uint64_t n = count();
    if (n == 0) return 0;
    const auto rank = static_cast<std::uint64_t>(q * static_cast<double>(n - 1)) + 1;
    std::uint64_t seen = 0;
    for (int b = 0; b < kBuckets; ++b) {
      seen += counts_[b].load(std::memory_order_relaxed);
      if (seen >= rank) {
        const std::uint64_t edge = upper_edge(b);
        return edge < max() ? edge : max();
      }
    }
    return max();
  }

  /// Bucket index of a duration (exposed for tests).
  static int bucket_of(std::uint64_t v) noexcept {
    if (v < static_cast<std::uint64_t>(kExactBelow)) return static_cast<int>(v);
    const int exponent = 63 - __builtin_clzll(v);  // v in [2^e, 2^(e+1)), e >= 6
    if (exponent >= kMaxExponent) return kBuckets - 1;
    const int sub = static_cast<int>((v >> (exponent - 5)) & (kSubBuckets - 1));
    return kExactBelow + (exponent - 6) * kSubBuckets + sub;
  }
  /// Largest duration that falls in bucket b.
  static std::uint64_t upper_edge(int b) noexcept {
    if (b < kExactBelow) return static_cast<std::uint64_t>(b);
    const int exponent = 6 + (b - kExactBelow) / kSubBuckets;
    const int sub = (b - kExactBelow) % kSubBuckets;
    const std::uint64_t width = 1ull << (exponent - 5);
    return (1ull << exponent) + static_cast<std::uint64_t>(sub + 1) * width - 1;
  }

 private:
  static void bump(std::atomic<std::uint64_t>& c) noexcept {
    c.store(c.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);  // single writer
  }

  std::array<std::atomic<std::uint64_t>, kBuckets> counts_{};
  std::atomic<std::uint64_t> count_{0};
  std::atomic<std::uint64_t> sum_{0};
  std::atomic<std::uint64_t> max_{0};
  std::atomic<std::uint64_t> min_{std::numeric_limits<std::uint64_t>::max()};
};

}  // namespace ganglion
