#pragma once
/// @file channel.hpp
/// Connections between an output and an input, one class per policy.
///
/// A channel is created by the graph at configuration time and owned by it.
/// The writer's executor thread calls push() after the writer's update(); the
/// reader's executor thread calls pull_latest() before the reader's update()
/// (and the reader's component may call pop() during it). Only push, pull and
/// pop run on real-time threads, and none of them allocates, locks or blocks.
///
/// | policy    | threads         | mechanism                                   |
/// |-----------|-----------------|---------------------------------------------|
/// | latest    | same group      | DirectChannel: plain copy                   |
/// | latest    | across groups   | LatestChannel: wait-free triple buffer      |
/// | queue(N)  | any             | QueueChannel: wait-free SPSC ring, drops counted |
/// | delay(1)  | same group      | DelayChannel: reader sees the previous tick |

#include <cstdint>
#include <memory>
#include <string>

#include "runtime/latest_value.hpp"
#include "runtime/sample.hpp"
#include "runtime/spsc_ring.hpp"

namespace ganglion {

/// How a connection delivers samples.
enum class ChannelKind { kDirect, kLatest, kQueue, kDelay };

/// "direct", "latest", "queue", "delay".
const char* to_string(ChannelKind kind);

/// Type-erased part of every channel.
class ChannelBase {
 public:
  virtual ~ChannelBase() = default;
  /// The delivery mechanism.
  virtual ChannelKind kind() const noexcept = 0;
  /// Samples refused because a queue was full (0 for other kinds).
  virtual std::uint64_t dropped() const noexcept { return 0; }
  /// Called by the writer's executor at the end of every tick of its group
  /// (DelayChannel makes the tick's sample visible here).
  virtual void end_tick() noexcept {}
};

/// A channel carrying Sample<T>.
template <class T>
class Channel : public ChannelBase {
 public:
  /// Writer side: offers a new sample.
  virtual void push(const Sample<T>& sample) noexcept = 0;
  /// Reader side, once per tick: if the channel holds a sample newer than
  /// `into` (by sequence number; for a queue, the oldest undelivered one),
  /// copies it into `into` and returns true.
  virtual bool pull_latest(Sample<T>& into) noexcept = 0;
  /// Reader side: takes the next undelivered sample into `into`.
  virtual bool pop(Sample<T>& into) noexcept = 0;
};

/// Same-thread latest-value connection: the reader runs after the writer in
/// the group's order, so a plain copy is enough.
template <class T>
class DirectChannel final : public Channel<T> {
 public:
  ChannelKind kind() const noexcept override { return ChannelKind::kDirect; }
  void push(const Sample<T>& sample) noexcept override { slot_ = sample; }
  bool pull_latest(Sample<T>& into) noexcept override {
    if (slot_.seq == into.seq) return false;
    into = slot_;
    return true;
  }
  bool pop(Sample<T>& into) noexcept override { return pull_latest(into); }

 private:
  Sample<T> slot_;
};

/// Same-thread connection with one tick of delay: a sample pushed during
/// tick k becomes visible at the end of tick k, so the reader sees it during
/// tick k+1 whatever its place in the order. Breaks algebraic loops.
template <class T>
class DelayChannel final : public Channel<T> {
 public:
  ChannelKind kind() const noexcept override { return ChannelKind::kDelay; }
  void push(const Sample<T>& sample) noexcept override { pending_ = sample; }
  void end_tick() noexcept override {
    if (pending_.seq != visible_.seq) visible_ = pending_;
  }
  bool pull_latest(Sample<T>& into) noexcept override {
    if (visible_.seq == into.seq) return false;
    into = visible_;
    return true;
  }
  bool pop(Sample<T>& into) noexcept override { return pull_latest(into); }

 private:
  Sample<T> pending_;  // written this tick
  Sample<T> visible_;  // what the reader sees
};

/// Cross-thread latest-value connection through a wait-free triple buffer:
/// the reader always sees the newest complete sample.
template <class T>
class LatestChannel final : public Channel<T> {
 public:
  ChannelKind kind() const noexcept override { return ChannelKind::kLatest; }
  void push(const Sample<T>& sample) noexcept override { cell_.write(sample); }
  bool pull_latest(Sample<T>& into) noexcept override {
    const Sample<T>& newest = cell_.read();
    if (newest.seq == into.seq) return false;
    into = newest;
    return true;
  }
  bool pop(Sample<T>& into) noexcept override { return pull_latest(into); }

 private:
  LatestValue<Sample<T>> cell_;
};

/// Bounded queue connection: every sample is delivered, in order, until the
/// ring is full; then new samples are dropped and counted. Each tick's pull
/// delivers the oldest undelivered sample; the reader takes further ones
/// within the tick with Input::pop().
template <class T>
class QueueChannel final : public Channel<T> {
 public:
  explicit QueueChannel(std::size_t capacity) : ring_(capacity) {}
  ChannelKind kind() const noexcept override { return ChannelKind::kQueue; }
  std::uint64_t dropped() const noexcept override { return ring_.dropped(); }
  void push(const Sample<T>& sample) noexcept override { ring_.try_push(sample); }
  bool pull_latest(Sample<T>& into) noexcept override { return ring_.try_pop(into); }
  bool pop(Sample<T>& into) noexcept override { return ring_.try_pop(into); }
  /// The ring, for telemetry readers that inspect fill level.
  const SpscRing<Sample<T>>& ring() const noexcept { return ring_; }

 private:
  SpscRing<Sample<T>> ring_;
};

/// A channel of the given kind carrying Sample<T> (configuration time).
template <class T>
std::unique_ptr<Channel<T>> make_channel(ChannelKind kind, std::size_t capacity) {
  switch (kind) {
    case ChannelKind::kDirect:
      return std::make_unique<DirectChannel<T>>();
    case ChannelKind::kLatest:
      return std::make_unique<LatestChannel<T>>();
    case ChannelKind::kQueue:
      return std::make_unique<QueueChannel<T>>(capacity);
    case ChannelKind::kDelay:
      return std::make_unique<DelayChannel<T>>();
  }
  return nullptr;
}

}  // namespace ganglion
