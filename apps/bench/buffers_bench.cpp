// Wait-free buffers against their peers, in one binary and one run:
//  - spsc_throughput: items per second through a bounded SPSC queue between
//    two pinned threads (producer on CPU 1, consumer on CPU 0), for
//    ganglion::SpscRing, boost::lockfree::spsc_queue and
//    moodycamel::ReaderWriterQueue, with 8-byte and 64-byte items;
//  - latest_*: the cost of one write and one read of the latest-value cell
//    (triple buffer) against a mutex-protected value.
// Run: build/apps/bench/ganglion-bench-buffers  (see README for figures)
#include <benchmark/benchmark.h>

#include <readerwriterqueue/readerwriterqueue.h>
#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>

#include "bench/ratio_reporter.hpp"
#include "runtime/latest_value.hpp"
#include "runtime/spsc_ring.hpp"

namespace {

constexpr std::size_t kCapacity = 1024;
constexpr std::uint64_t kItems = 1u << 20;

struct Item64 {
  std::uint64_t words[8] = {};
};

template <class T>
T make_item(std::uint64_t i) {
  if constexpr (std::is_same_v<T, std::uint64_t>) {
    return i;
  } else {
    T t;
    t.words[0] = i;
    return t;
  }
}

template <class T>
std::uint64_t key(const T& t) {
  if constexpr (std::is_same_v<T, std::uint64_t>) {
    return t;
  } else {
    return t.words[0];
  }
}

// Adapters: one shape for the three queues.
template <class T>
struct GanglionQueue {
  ganglion::SpscRing<T> q{kCapacity};
  bool push(const T& v) { return q.try_push(v); }
  bool pop(T& v) { return q.try_pop(v); }
};
template <class T>
struct BoostQueue {
  boost::lockfree::spsc_queue<T> q{kCapacity};
  bool push(const T& v) { return q.push(v); }
  bool pop(T& v) { return q.pop(v); }
};
template <class T>
struct MoodycamelQueue {
  moodycamel::ReaderWriterQueue<T> q{kCapacity};
  bool push(const T& v) { return q.try_enqueue(v); }
  bool pop(T& v) { return q.try_dequeue(v); }
};

// Each iteration moves kItems items from a pinned producer thread to the
// pinned benchmark thread; the consumer checks order so nothing is optimised away.
template <template <class> class Queue, class T>
void spsc_throughput(benchmark::State& state) {
  ganglion::bench::pin_this_thread(0);
  for (auto _ : state) {
    // On the heap, as the graph's channels are: a queue on this stack would
    // share cache lines with the benchmark's own locals.
    auto owned = std::make_unique<Queue<T>>();
    Queue<T>& queue = *owned;
    std::atomic<bool> go{false};
    std::thread producer([&] {
      ganglion::bench::pin_this_thread(1);
      while (!go.load(std::memory_order_acquire)) {
      }
      for (std::uint64_t i = 0; i < kItems; ++i) {
        const T item = make_item<T>(i);
        while (!queue.push(item)) {
        }
      }
    });
    go.store(true, std::memory_order_release);
    T out{};
    std::uint64_t expected = 0;
    while (expected < kItems) {
      if (queue.pop(out)) {
        if (key(out) != expected) state.SkipWithError("out of order");
        ++expected;
      }
    }
    producer.join();
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kItems));
  state.counters["ns/item"] = benchmark::Counter(
      static_cast<double>(kItems),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void spsc_u64_ganglion(benchmark::State& s) {
  spsc_throughput<GanglionQueue, std::uint64_t>(s);
}
void spsc_u64_boost(benchmark::State& s) {
  spsc_throughput<BoostQueue, std::uint64_t>(s);
}
void spsc_u64_moodycamel(benchmark::State& s) {
  spsc_throughput<MoodycamelQueue, std::uint64_t>(s);
}
void spsc_64B_ganglion(benchmark::State& s) {
  spsc_throughput<GanglionQueue, Item64>(s);
}
void spsc_64B_boost(benchmark::State& s) {
  spsc_throughput<BoostQueue, Item64>(s);
}
void spsc_64B_moodycamel(benchmark::State& s) {
  spsc_throughput<MoodycamelQueue, Item64>(s);
}

BENCHMARK(spsc_u64_ganglion)
    ->Name("spsc_throughput_u64:ganglion")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(spsc_u64_boost)
    ->Name("spsc_throughput_u64:boost_lockfree")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(spsc_u64_moodycamel)
    ->Name("spsc_throughput_u64:moodycamel")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(spsc_64B_ganglion)
    ->Name("spsc_throughput_64B:ganglion")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(spsc_64B_boost)
    ->Name("spsc_throughput_64B:boost_lockfree")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(spsc_64B_moodycamel)
    ->Name("spsc_throughput_64B:moodycamel")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// Single-thread cost of one write followed by one read of the newest value.
struct MutexValue {
  std::mutex m;
  Item64 v;
  void write(const Item64& x) {
    std::lock_guard<std::mutex> l(m);
    v = x;
  }
  Item64 read() {
    std::lock_guard<std::mutex> l(m);
    return v;
  }
};

void latest_write_read_ganglion(benchmark::State& state) {
  ganglion::LatestValue<Item64> cell;
  std::uint64_t i = 0;
  for (auto _ : state) {
    cell.write(make_item<Item64>(++i));
    benchmark::DoNotOptimize(cell.read());
  }
}
void latest_write_read_mutex(benchmark::State& state) {
  MutexValue cell;
  std::uint64_t i = 0;
  for (auto _ : state) {
    cell.write(make_item<Item64>(++i));
    benchmark::DoNotOptimize(cell.read());
  }
}
BENCHMARK(latest_write_read_ganglion)->Name("latest_write_read_64B:ganglion");
BENCHMARK(latest_write_read_mutex)->Name("latest_write_read_64B:mutex");

// A reader on CPU 0 taking the newest value while a writer on CPU 1 writes
// continuously: the cost a 100 Hz planner's reader pays against a 1 kHz writer.
template <class Cell>
void latest_contended(benchmark::State& state) {
  ganglion::bench::pin_this_thread(0);
  Cell cell;
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    ganglion::bench::pin_this_thread(1);
    std::uint64_t i = 0;
    while (!stop.load(std::memory_order_relaxed)) cell.write(make_item<Item64>(++i));
  });
  for (auto _ : state) benchmark::DoNotOptimize(cell.read());
  stop.store(true);
  writer.join();
}
struct GanglionCell {
  ganglion::LatestValue<Item64> c;
  void write(const Item64& x) { c.write(x); }
  Item64 read() { return c.read(); }
};
void latest_contended_ganglion(benchmark::State& s) {
  latest_contended<GanglionCell>(s);
}
void latest_contended_mutex(benchmark::State& s) {
  latest_contended<MutexValue>(s);
}
BENCHMARK(latest_contended_ganglion)->Name("latest_read_contended_64B:ganglion")->UseRealTime();
BENCHMARK(latest_contended_mutex)->Name("latest_read_contended_64B:mutex")->UseRealTime();

}  // namespace
