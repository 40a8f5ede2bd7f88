// LatencyHistogram: bucket edges, and percentiles within 1/32 of the exact
// order statistic of a seeded random sample.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "runtime/latency_histogram.hpp"
#include "support/test_options.hpp"

using ganglion::LatencyHistogram;

TEST_CASE("buckets are contiguous and each value falls inside its bucket") {
  std::uint64_t expected_low = 0;
  for (int b = 0; b < LatencyHistogram::kBuckets - 1; ++b) {
    const std::uint64_t hi = LatencyHistogram::upper_edge(b);
    REQUIRE(hi >= expected_low);
    CHECK(LatencyHistogram::bucket_of(expected_low) == b);
    CHECK(LatencyHistogram::bucket_of(hi) == b);
    expected_low = hi + 1;
  }
  CHECK(LatencyHistogram::bucket_of(~0ull) == LatencyHistogram::kBuckets - 1);
}

TEST_CASE("percentiles of a seeded log-normal sample are within 1/32 of exact") {
  std::mt19937_64 rng(ganglion::test::options().seed);
  std::lognormal_distribution<double> d(10.0, 1.5);  // median ~22 us, long tail
  LatencyHistogram h;
  std::vector<std::uint64_t> v;
  for (int i = 0; i < 200000; ++i) {
    v.push_back(static_cast<std::uint64_t>(d(rng)));
    h.add(static_cast<std::int64_t>(v.back()));
  }
  std::sort(v.begin(), v.end());
  for (double q : {0.5, 0.9, 0.99, 0.999}) {
    CAPTURE(q);
    const double exact = static_cast<double>(v[static_cast<std::size_t>(q * (v.size() - 1))]);
    const double got = static_cast<double>(h.percentile(q));
    CHECK(got >= exact);
    CHECK(got <= exact * (1.0 + 1.0 / 32) + 1);
  }
  CHECK(h.max() == v.back());
  CHECK(h.min() == v.front());
  CHECK(h.count() == v.size());
}
