#pragma once
/// @file latest_value.hpp
/// Wait-free latest-value cell (triple buffer) for one writer and one reader.
///
/// Contract
/// - Exactly one writer thread calls write(); exactly one reader thread
///   calls read() / read_if_new(). Any thread may call writes().
/// - Both sides are wait-free: one atomic exchange each, no locks, no
///   allocation, no system calls. The writer never waits for the reader and
///   may overwrite values the reader never saw: the reader always gets the
///   newest *complete* value, never a torn one.
///
/// Slots and ownership
/// - Three slots. The writer owns `back_` (the slot it fills next); the
///   reader owns `front_` (the slot it reads); the third slot is "in the
///   middle" and its index lives in `state_` together with a `kFresh` bit
///   that says the middle holds a value the reader has not taken yet.
/// - write(): fill back_, then exchange it with the middle (setting kFresh);
///   the old middle becomes the new back_.
/// - read(): if kFresh is set, exchange front_ with the middle (clearing
///   kFresh); then read front_.
///
/// Memory ordering
/// - The writer's exchange is a release: the filled slot is published with
///   the index. The reader's exchange is an acquire: it sees that slot whole.
/// - The reader's exchange is also a release, and the writer's an acquire, so
///   the writer only reuses a slot after the reader has finished reading it.
///   Hence both exchanges are acq_rel.

#include <atomic>
#include <cstdint>

#include "runtime/cache_line.hpp"

namespace ganglion {

template <class T>
class LatestValue {
 public:
  LatestValue() = default;
  LatestValue(const LatestValue&) = delete;
  LatestValue& operator=(const LatestValue&) = delete;

  /// Writer: publishes a copy of `value` as the newest value.
  void write(const T& value) noexcept {
    slots_[writer_.back].value = value;
    const std::uint8_t prev = state_.exchange(static_cast<std::uint8_t>(writer_.back | kFresh),
                                              std::memory_order_acq_rel);  // publish, reclaim
    writer_.back = prev & kIndexMask;
    writer_.writes.store(writer_.writes.load(std::memory_order_relaxed) + 1,
                         std::memory_order_relaxed);  // writer-owned counter
  }

  /// Reader: takes the newest value if there is one it has not seen.
  /// Returns true and copies it into `out` only then.
  bool read_if_new(T& out) noexcept {
    if ((state_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    take();
    out = slots_[reader_.front].value;
    return true;
  }

  /// Reader: the newest value (a default-constructed T before any write).
  const T& read() noexcept {
    if ((state_.load(std::memory_order_relaxed) & kFresh) != 0) take();
    return slots_[reader_.front].value;
  }

  /// Number of write() calls so far.
  std::uint64_t writes() const noexcept { return writer_.writes.load(std::memory_order_relaxed); }

 private:
  static constexpr std::uint8_t kIndexMask = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;

  void take() noexcept {
    const std::uint8_t prev = state_.exchange(reader_.front, std::memory_order_acq_rel);
    reader_.front = prev & kIndexMask;
  }

  struct alignas(kCacheLine) Slot {
    T value{};
  };
  Slot slots_[3];

  alignas(kCacheLine) std::atomic<std::uint8_t> state_{1};  // middle index | kFresh
  struct alignas(kCacheLine) WriterSide {
    std::uint8_t back = 0;                 // writer-owned slot index
    std::atomic<std::uint64_t> writes{0};  // written by writer only
  };
  struct alignas(kCacheLine) ReaderSide {
    std::uint8_t front = 2;  // reader-owned slot index
  };
  WriterSide writer_;
  ReaderSide reader_;
};

}  // namespace ganglion
