// Ports through each channel kind: freshness (never / fresh / stale),
// queue delivery and drop counts, delay semantics.
#include <doctest/doctest.h>

#include "runtime/channel.hpp"
#include "runtime/port.hpp"
#include "runtime/test_components.hpp"

using namespace ganglion;

namespace {
struct Pair {
  test::Counter writer;
  test::Recorder reader;
  std::unique_ptr<ChannelBase> channel;
  explicit Pair(ChannelKind kind, std::size_t capacity = 0) {
    channel = writer.out.connect_to(reader.in, kind, capacity);
  }
  void write(double v, std::int64_t t) {
    writer.next = v;
    writer.step(Tick{t, 1, 0});  // writes v stamped t
    writer.out.flush();
  }
};
}  // namespace

TEST_CASE("direct channel: never, fresh, stale") {
  Pair p(ChannelKind::kDirect);
  p.reader.in.pull();
  CHECK(p.reader.in.freshness() == Freshness::kNever);
  CHECK_FALSE(p.reader.in.has_value());
  p.write(5.0, 10);
  p.reader.in.pull();
  CHECK(p.reader.in.freshness() == Freshness::kFresh);
  CHECK(p.reader.in.value() == 5.0);
  CHECK(p.reader.in.sample().stamp_ns == 10);
  p.reader.in.pull();
  CHECK(p.reader.in.freshness() == Freshness::kStale);
  CHECK(p.reader.in.value() == 5.0);
}

TEST_CASE("a flush without a new write pushes nothing") {
  Pair p(ChannelKind::kDirect);
  p.write(1.0, 1);
  p.reader.in.pull();
  p.writer.out.flush();
  p.reader.in.pull();
  CHECK(p.reader.in.freshness() == Freshness::kStale);
}

TEST_CASE("latest channel delivers only the newest") {
  Pair p(ChannelKind::kLatest);
  p.write(1.0, 1);
  p.write(2.0, 2);
  p.write(3.0, 3);
  p.reader.in.pull();
  CHECK(p.reader.in.value() == 3.0);
  CHECK(p.reader.in.sample().seq == 3);
  CHECK(p.reader.in.is_fresh());
}

TEST_CASE("queue channel delivers everything up to capacity, counts the rest") {
  Pair p(ChannelKind::kQueue, 4);
  for (int i = 1; i <= 6; ++i) p.write(i, i);
  CHECK(p.channel->dropped() == 2);
  p.reader.in.pull();  // a tick delivers the oldest sample
  CHECK(p.reader.in.value() == 1);
  CHECK(p.reader.in.is_fresh());
  for (int i = 1; i <= 4; ++i) {  // pop() gives it, then the rest
    REQUIRE(p.reader.in.pop());
    CHECK(p.reader.in.value() == i);
  }
  CHECK_FALSE(p.reader.in.pop());
  p.reader.in.pull();
  CHECK_FALSE(p.reader.in.is_fresh());
}

TEST_CASE("pop on a latest connection returns each new sample once") {
  Pair p(ChannelKind::kDirect);
  p.write(1.0, 1);
  p.reader.in.pull();
  CHECK(p.reader.in.pop());
  CHECK_FALSE(p.reader.in.pop());
}

TEST_CASE("delay channel shows a sample only after the writer's tick ends") {
  Pair p(ChannelKind::kDelay);
  p.write(1.0, 1);
  p.reader.in.pull();
  CHECK(p.reader.in.freshness() == Freshness::kNever);
  p.channel->end_tick();
  p.reader.in.pull();
  CHECK(p.reader.in.value() == 1.0);
  p.write(2.0, 2);
  p.reader.in.pull();
  CHECK(p.reader.in.value() == 1.0);
  CHECK(p.reader.in.freshness() == Freshness::kStale);
  p.channel->end_tick();
  p.reader.in.pull();
  CHECK(p.reader.in.value() == 2.0);
}
