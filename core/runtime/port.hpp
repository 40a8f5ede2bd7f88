#pragma once
/// @file port.hpp
/// Typed ports: Input<T> and Output<T>, declared as members of a component.
///
///     class Pd : public Component {
///       Input<JointState> state{this, "state", "measured joint state"};
///       Output<JointEffort> effort{this, "effort", "commanded efforts"};
///     };
///
/// A port registers itself with its component on construction, so the graph
/// can find it by name and check the value type of a connection at run time.
/// Reading and writing ports is real-time safe: no allocation, no locks.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/channel.hpp"
#include "runtime/port_type.hpp"
#include "runtime/recorder.hpp"
#include "runtime/sample.hpp"

namespace ganglion {

class Component;

/// Direction of a port.
enum class PortDirection { kInput, kOutput };

/// Options of an input port.
struct InputOptions {
  /// A required input must be connected for the graph to validate.
  bool required = true;
  /// Direct feedthrough: some output of this component depends on this
  /// input within the same tick, so the writer must run first. An input
  /// read only by advance() (a plant's effort input: its outputs depend on
  /// its state, not on this tick's input) sets this false, and then
  /// imposes no order and cannot close an algebraic loop.
  bool feedthrough = true;
};

/// Freshness of an input at the current tick.
enum class Freshness {
  kNever,  ///< nothing was ever received
  kFresh,  ///< a new sample arrived for this tick
  kStale,  ///< the value is from an earlier tick
};

/// Type-erased part of every port.
class PortBase {
 public:
  PortBase(const PortBase&) = delete;
  PortBase& operator=(const PortBase&) = delete;
  virtual ~PortBase() = default;

  const std::string& name() const { return name_; }
  const std::string& doc() const { return doc_; }
  PortDirection direction() const { return direction_; }
  /// Run-time name of the value type, e.g. "JointState".
  const char* type_name() const { return type_name_; }
  /// The component that owns this port.
  Component& owner() const { return *owner_; }

 protected:
  PortBase(Component* owner, std::string name, std::string doc, PortDirection direction,
           const char* type_name);

  /// Release time of the owner's current tick, ns.
  std::int64_t now_ns() const;

 private:
  Component* owner_;
  std::string name_;
  std::string doc_;
  PortDirection direction_;
  const char* type_name_;
};

/// Type-erased interface of inputs, used by the executors.
class InputBase : public PortBase {
 public:
  const InputOptions& options() const { return options_; }
  /// True once a channel feeds this input.
  virtual bool connected() const noexcept = 0;
  /// Executor: fetch the newest sample from the channel, if any (RT-safe).
  virtual void pull() noexcept = 0;

 protected:
  InputBase(Component* owner, std::string name, std::string doc, const char* type_name,
            InputOptions options);

 private:
  InputOptions options_;
};

/// Type-erased interface of outputs, used by the executors and the graph.
class OutputBase : public PortBase {
 public:
  /// Executor: hand a sample written since the last flush to every channel.
  virtual void flush() noexcept = 0;
  /// Number of writes so far.
  virtual std::uint64_t writes() const noexcept = 0;
  /// Graph: makes a channel of `kind` from this output to `input`, which
  /// must carry the same value type (the graph has checked type_name()).
  virtual std::unique_ptr<ChannelBase> connect_to(InputBase& input, ChannelKind kind,
                                                  std::size_t capacity) = 0;
  /// Graph: a recording tap of `capacity` samples attached to this output,
  /// or nullptr if the value type is not Recordable (configuration time).
  virtual std::unique_ptr<RecordingTap> make_recording_tap(std::size_t capacity) = 0;

 protected:
  OutputBase(Component* owner, std::string name, std::string doc, const char* type_name);
};

/// An input port receiving values of type T.
template <class T>
class Input final : public InputBase {
 public:
  Input(Component* owner, std::string name, std::string doc, InputOptions options = {})
      : InputBase(owner, std::move(name), std::move(doc), port_type_name<T>(), options) {}

  /// The most recent value (a default-constructed T if never written).
  const T& value() const noexcept { return sample_.value; }
  /// The most recent sample with its stamp and sequence number.
  const Sample<T>& sample() const noexcept { return sample_; }
  /// Whether the value is new at this tick, old, or was never written.
  Freshness freshness() const noexcept {
    if (sample_.seq == 0) return Freshness::kNever;
    return fresh_ ? Freshness::kFresh : Freshness::kStale;
  }
  /// True if a new sample arrived for this tick.
  bool is_fresh() const noexcept { return fresh_; }
  /// True if any sample was ever received.
  bool has_value() const noexcept { return sample_.seq != 0; }

  /// Takes samples one at a time into value()/sample(): first the one this
  /// tick delivered (if fresh), then, on a queue connection, each further
  /// queued sample, oldest first. Returns false when none is left, so
  /// `while (in.pop()) use(in.value());` sees every sample exactly once.
  bool pop() noexcept {
    if (fresh_ && !popped_) {
      popped_ = true;
      return true;
    }
    return source_ != nullptr && source_->kind() == ChannelKind::kQueue && source_->pop(sample_);
  }

  bool connected() const noexcept override { return source_ != nullptr; }
  void pull() noexcept override {
    popped_ = false;
    fresh_ = source_ != nullptr && source_->pull_latest(sample_);
  }

  /// Graph: attach the channel that feeds this input.
  void attach(Channel<T>* source) noexcept { source_ = source; }

 private:
  Channel<T>* source_ = nullptr;
  Sample<T> sample_;
  bool fresh_ = false;
  bool popped_ = false;
};

/// An output port publishing values of type T.
template <class T>
class Output final : public OutputBase {
 public:
  Output(Component* owner, std::string name, std::string doc)
      : OutputBase(owner, std::move(name), std::move(doc), port_type_name<T>()) {}

  /// Publishes a copy of `value`, stamped with the current tick's time.
  void write(const T& value) noexcept {
    sample_.value = value;
    commit();
  }
  /// In-place access to the next value; call commit() when it is filled.
  /// Saves a copy for large values.
  T& value() noexcept { return sample_.value; }
  /// Publishes the value filled in through value().
  void commit() noexcept {
    sample_.stamp_ns = now_ns();
    ++sample_.seq;
  }
  /// The last published sample (seq 0 if never published).
  const Sample<T>& sample() const noexcept { return sample_; }

  void flush() noexcept override {
    if (sample_.seq == flushed_seq_) return;
    for (Channel<T>* sink : sinks_) sink->push(sample_);
    flushed_seq_ = sample_.seq;
  }
  std::uint64_t writes() const noexcept override { return sample_.seq; }
  std::unique_ptr<ChannelBase> connect_to(InputBase& input, ChannelKind kind,
                                          std::size_t capacity) override {
    std::unique_ptr<Channel<T>> channel = make_channel<T>(kind, capacity);
    attach(channel.get());
    static_cast<Input<T>&>(input).attach(channel.get());
    return channel;
  }
  std::unique_ptr<RecordingTap> make_recording_tap(std::size_t capacity) override {
    if constexpr (Recordable<T>) {
      auto tap = std::make_unique<TypedRecordingTap<T>>(capacity);
      attach(&tap->channel());
      return tap;
    } else {
      (void)capacity;
      return nullptr;
    }
  }

  /// Graph: add a channel that receives every published sample
  /// (configuration time; allocates).
  void attach(Channel<T>* sink) { sinks_.push_back(sink); }

 private:
  Sample<T> sample_;
  std::uint64_t flushed_seq_ = 0;
  std::vector<Channel<T>*> sinks_;
};

}  // namespace ganglion
