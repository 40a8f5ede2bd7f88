#pragma once
/// @file spsc_ring.hpp
/// Bounded wait-free single-producer / single-consumer ring.
///
/// Contract
/// - Exactly one producer thread calls try_push(); exactly one consumer
///   thread calls try_pop() / front() / pop(). Any thread may call the
///   const observers (capacity, size_approx, dropped, pushed).
/// - try_push and try_pop are wait-free: a bounded number of steps, no locks,
///   no system calls, no allocation. All storage is allocated in the
///   constructor (configuration time).
/// - When the ring is full, try_push returns false, counts the item as
///   dropped and leaves the ring unchanged: the producer never blocks and the
///   consumer never loses an item it was promised.
/// - Items come out in the order they went in, each exactly once.
///
/// Indices
/// - `tail_` (next slot to write) is written only by the producer; `head_`
///   (next slot to read) only by the consumer. Both are 64-bit counters that
///   never wrap in practice (2^64 items); the slot is counter & mask.
/// - Each side keeps a private cached copy of the other side's index and
///   re-reads the shared one only when the cache says full/empty, so in
///   steady state each operation touches one shared cache line.
/// - Producer-owned and consumer-owned fields live on separate cache lines;
///   the drop counter has a line of its own.
///
/// Memory ordering
/// - Producer: write slot, then tail_.store(release): publishes the slot.
///   Consumer: tail_.load(acquire) before reading the slot: sees it whole.
/// - Consumer: read slot, then head_.store(release): frees the slot.
///   Producer: head_.load(acquire) before overwriting: the read is finished.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "runtime/cache_line.hpp"

namespace ganglion {

template <class T>
class SpscRing {
 public:
  /// A ring holding at most `capacity` items (>= 1). Allocates the slots.
  explicit SpscRing(std::size_t capacity)
      : capacity_(capacity == 0 ? 1 : capacity),
        mask_(round_up_pow2(capacity_) - 1),
        slots_(std::make_unique<T[]>(mask_ + 1)) {}

  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  /// Producer: appends a copy of `item`. Returns false, and counts a drop,
  /// when the ring already holds capacity() items.
  bool try_push(const T& item) noexcept {
    const std::uint64_t tail = producer_.tail.load(std::memory_order_relaxed);  // own index
    if (tail - producer_.head_cache == capacity_) {
      producer_.head_cache = consumer_.head.load(std::memory_order_acquire);
      if (tail - producer_.head_cache == capacity_) {
        dropped_.count.store(dropped_.count.load(std::memory_order_relaxed) + 1,
                             std::memory_order_relaxed);  // producer-owned counter
        return false;
      }
    }
    slots_[tail & mask_] = item;
    producer_.tail.store(tail + 1, std::memory_order_release);  // publish the slot
    return true;
  }

  /// Consumer: moves the oldest item into `out`. Returns false when empty.
  bool try_pop(T& out) noexcept {
    const std::uint64_t head = consumer_.head.load(std::memory_order_relaxed);  // own index
    if (head == consumer_.tail_cache) {
      consumer_.tail_cache = producer_.tail.load(std::memory_order_acquire);
      if (head == consumer_.tail_cache) return false;
    }
    out = slots_[head & mask_];
    consumer_.head.store(head + 1, std::memory_order_release);  // free the slot
    return true;
  }

  /// Consumer: the oldest item, or nullptr when empty. Valid until pop().
  const T* front() noexcept {
    const std::uint64_t head = consumer_.head.load(std::memory_order_relaxed);  // own index
    if (head == consumer_.tail_cache) {
      consumer_.tail_cache = producer_.tail.load(std::memory_order_acquire);
      if (head == consumer_.tail_cache) return nullptr;
    }
    return &slots_[head & mask_];
  }

  /// Consumer: releases the item front() returned. Only after front() != nullptr.
  void pop() noexcept {
    const std::uint64_t head = consumer_.head.load(std::memory_order_relaxed);
    consumer_.head.store(head + 1, std::memory_order_release);  // free the slot
  }

  /// Maximum number of items held at once.
  std::size_t capacity() const noexcept { return capacity_; }

  /// Items currently held; exact when called by either side with the other idle.
  std::size_t size_approx() const noexcept {
    const std::uint64_t tail = producer_.tail.load(std::memory_order_acquire);
    const std::uint64_t head = consumer_.head.load(std::memory_order_acquire);
    return static_cast<std::size_t>(tail - head);
  }

  /// Items refused because the ring was full, since construction.
  std::uint64_t dropped() const noexcept { return dropped_.count.load(std::memory_order_relaxed); }

  /// Items accepted since construction.
  std::uint64_t pushed() const noexcept { return producer_.tail.load(std::memory_order_relaxed); }

 private:
  static std::size_t round_up_pow2(std::size_t n) {
    std::size_t p = 1;
    while (p < n) p <<= 1;
    return p;
  }

  // Read-only after construction, shared by both sides.
  alignas(kCacheLine) const std::uint64_t capacity_;
  const std::uint64_t mask_;
  const std::unique_ptr<T[]> slots_;

  struct alignas(kCacheLine) ProducerSide {
    std::atomic<std::uint64_t> tail{0};  // written by producer only
    std::uint64_t head_cache = 0;        // producer's copy of consumer.head
  };
  // On a line of its own: a producer retrying on a full ring bumps it on
  // every attempt, and must not invalidate the line the consumer polls.
  struct alignas(kCacheLine) DropCounter {
    std::atomic<std::uint64_t> count{0};  // written by producer only
  };
  struct alignas(kCacheLine) ConsumerSide {
    std::atomic<std::uint64_t> head{0};  // written by consumer only
    std::uint64_t tail_cache = 0;        // consumer's copy of producer.tail
  };
  ProducerSide producer_;
  ConsumerSide consumer_;
  DropCounter dropped_;
};

}  // namespace ganglion
