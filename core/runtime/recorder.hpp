#pragma once
/// @file recorder.hpp
/// Recording taps: a telemetry tap on any output whose value type can list
/// its fields, drained by a non-real-time thread into CSV.
///
/// A value type opts in by visiting its fields in a fixed order:
///     template <class F> void visit_fields(F&& f) const { f("q", q); f("qdot", qdot); }
/// where each field is a number or a vector-like object (size() and
/// operator()(i), e.g. an Eigen vector). Arithmetic types record as one
/// field called "value". The runtime stays ignorant of the types themselves.

#include <concepts>
#include <cstdint>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

#include "runtime/channel.hpp"

namespace ganglion {

/// Types with visit_fields().
template <class T>
concept FieldVisitable = requires(const T& t) {
  t.visit_fields([](const char*, const auto&) {});
};

/// Types a recording tap can write.
template <class T>
concept Recordable = std::is_arithmetic_v<T> || FieldVisitable<T>;

/// One sample of a recording tap, flattened to numbers.
struct TapRow {
  std::int64_t stamp_ns = 0;
  std::uint64_t seq = 0;
  std::vector<double> values;      ///< every scalar field, in visit_fields order
  std::vector<std::string> names;  ///< their names ("q[0]"), filled only when asked
};

/// Type-erased reader side of a recording tap (one non-RT thread).
class RecordingTap {
 public:
  virtual ~RecordingTap() = default;
  /// Takes the oldest queued sample into `row` (its names too if
  /// `with_names`); false if none is queued. Allocates (non-RT side).
  virtual bool pop(TapRow& row, bool with_names) = 0;
  /// Writes every queued sample as a CSV row "t,seq,fields..." (a header
  /// row first, from the first sample's sizes). Returns rows written.
  virtual std::size_t drain(std::FILE* out) = 0;
  /// Samples lost because the tap's queue was full.
  virtual std::uint64_t dropped() const = 0;
};

namespace detail {

template <class V>
void for_each_scalar(const char* name, const V& v, auto&& emit) {
  if constexpr (std::is_arithmetic_v<V>) {
    emit(std::string(name), static_cast<double>(v));
  } else {
    for (long i = 0; i < static_cast<long>(v.size()); ++i) {
      emit(std::string(name) + "[" + std::to_string(i) + "]", static_cast<double>(v(i)));
    }
  }
}

template <class T>
void for_each_field(const T& value, auto&& emit) {
  if constexpr (std::is_arithmetic_v<T>) {
    for_each_scalar("value", value, emit);
  } else {
    value.visit_fields(
        [&](const char* name, const auto& field) { for_each_scalar(name, field, emit); });
  }
}

}  // namespace detail

/// The recording tap of an Output<T>: a queue channel plus CSV formatting.
template <Recordable T>
class TypedRecordingTap final : public RecordingTap {
 public:
  explicit TypedRecordingTap(std::size_t capacity) : queue_(capacity) {}
  /// The channel to attach to the output.
  QueueChannel<T>& channel() { return queue_; }

  std::size_t drain(std::FILE* out) override {
    std::size_t rows = 0;
    Sample<T> s;
    while (queue_.pop(s)) {
      if (!header_written_) {
        std::fputs("t,seq", out);
        detail::for_each_field(
            s.value, [&](const std::string& n, double) { std::fprintf(out, ",%s", n.c_str()); });
        std::fputc('\n', out);
        header_written_ = true;
      }
      std::fprintf(out, "%.9f,%llu", static_cast<double>(s.stamp_ns) * 1e-9,
                   static_cast<unsigned long long>(s.seq));
      // %.17g: doubles round-trip exactly, so recordings compare bit for bit.
      detail::for_each_field(s.value,
                             [&](const std::string&, double x) { std::fprintf(out, ",%.17g", x); });
      std::fputc('\n', out);
      ++rows;
    }
    return rows;
  }
  std::uint64_t dropped() const override { return queue_.dropped(); }

  bool pop(TapRow& row, bool with_names) override {
    Sample<T> s;
    if (!queue_.pop(s)) return false;
    row.stamp_ns = s.stamp_ns;
    row.seq = s.seq;
    row.values.clear();
    row.names.clear();
    detail::for_each_field(s.value, [&](const std::string& n, double x) {
      row.values.push_back(x);
      if (with_names) row.names.push_back(n);
    });
    return true;
  }

 private:
  QueueChannel<T> queue_;
  bool header_written_ = false;
};

}  // namespace ganglion
