// LatestValue: single-threaded semantics, then a two-thread stress test: the
// reader never sees a torn value, never goes back in time, and sees the last.
#include <doctest/doctest.h>

#include <atomic>
#include <cstdint>
#include <thread>

#include "runtime/latest_value.hpp"
#include "support/test_options.hpp"

using ganglion::LatestValue;

TEST_CASE("read before any write gives the default and no new value") {
  LatestValue<int> cell;
  int out = -1;
  CHECK_FALSE(cell.read_if_new(out));
  CHECK(out == -1);
  CHECK(cell.read() == 0);
  CHECK(cell.writes() == 0);
}

TEST_CASE("the reader gets the newest value once, then nothing new") {
  LatestValue<int> cell;
  cell.write(1);
  cell.write(2);
  cell.write(3);
  int out = 0;
  CHECK(cell.read_if_new(out));
  CHECK(out == 3);
  CHECK_FALSE(cell.read_if_new(out));
  CHECK(cell.read() == 3);
  cell.write(4);
  CHECK(cell.read() == 4);
  CHECK_FALSE(cell.read_if_new(out));
  for (int i = 5; i < 100; ++i) {
    cell.write(i);
    REQUIRE(cell.read_if_new(out));
    REQUIRE(out == i);
  }
  CHECK(cell.writes() == 99);
}

namespace {
struct Payload {
  std::uint64_t seq = 0;
  std::uint64_t inverse = ~0ull;
  double values[14] = {};  // large enough that a torn copy is likely if unsafe
  static Payload make(std::uint64_t s) {
    Payload p;
    p.seq = s;
    p.inverse = ~s;
    for (int i = 0; i < 14; ++i) p.values[i] = static_cast<double>(s) + i;
    return p;
  }
  bool consistent() const {
    if (inverse != ~seq) return false;
    for (int i = 0; i < 14; ++i) {
      if (values[i] != static_cast<double>(seq) + i) return false;
    }
    return true;
  }
};
}  // namespace

TEST_CASE("two-thread stress: never torn, never older, the last value arrives") {
  const std::uint64_t n = ganglion::test::count_or(10'000'000);
  LatestValue<Payload> cell;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (std::uint64_t s = 1; s <= n; ++s) cell.write(Payload::make(s));
    done.store(true, std::memory_order_release);
  });
  std::uint64_t last = 0, torn = 0, backwards = 0, reads = 0, distinct = 0;
  Payload p;
  auto check = [&] {
    ++distinct;
    if (!p.consistent()) ++torn;
    if (p.seq <= last) ++backwards;
    last = p.seq;
  };
  while (!done.load(std::memory_order_acquire)) {
    if (cell.read_if_new(p)) check();
    ++reads;
  }
  // The last write happens-before `done`, so it is visible now.
  if (cell.read_if_new(p)) check();
  writer.join();
  CHECK(torn == 0);
  CHECK(backwards == 0);
  CHECK(last == n);
  CHECK(cell.writes() == n);
  MESSAGE(n << " writes, " << distinct << " distinct values read in " << reads << " reads");
}
