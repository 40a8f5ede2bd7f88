#include "runtime/recording_service.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <optional>

#include "runtime/errors.hpp"
#include "runtime/graph.hpp"
#include "runtime/recorder.hpp"
#include "runtime/yaml_reader.hpp"

namespace ganglion {

namespace {

namespace fs = std::filesystem;

class RecordingService final : public Service {
 public:
  explicit RecordingService(const ServiceSection& section) {
    const std::string& f = section.file;
    const yaml::StrictMap m(*section.node, f, "section 'record'", {"file", "rate_hz", "ports"});
    path_ = m.string("file");
    if (path_.empty()) yaml::fail(m.where("file"), "record: 'file' must name a CSV file");
    if (m.has("rate_hz")) {
      rate_hz_ = m.real("rate_hz");
      if (!(rate_hz_ > 0.0) || rate_hz_ > 1e6) {
        yaml::fail(m.where("rate_hz"),
                   "record: rate_hz must be in (0, 1e6], found " + std::to_string(rate_hz_));
      }
    }
    const YAML::Node ports = m.required("ports");
    if (!ports.IsSequence() || ports.size() == 0) {
      yaml::fail(m.where("ports"), "record: 'ports' must be a non-empty list of component.port");
    }
    for (const auto& p : ports) {
      Port port;
      port.name = yaml::scalar(p, f, "an output 'component.port'");
      port.where = yaml::location(f, p);
      ports_.push_back(std::move(port));
    }
  }

  void attach(Graph& graph) override {
    double fastest = 0;
    for (Port& p : ports_) {
      const auto dot = p.name.rfind('.');
      const Component* c = dot == std::string::npos ? nullptr : graph.find(p.name.substr(0, dot));
      double hz = 0;
      if (c != nullptr) {
        for (const auto& g : graph.groups()) {
          if (g.spec.name == graph.group_of(*c)) hz = g.spec.rate_hz;
        }
      }
      fastest = std::max(fastest, hz);
      // Drained at least every 0.25 s: room for half a second of the writer's group.
      const auto capacity = static_cast<std::size_t>(std::min(1e6, std::ceil(hz * 0.5)) + 16);
      try {
        p.tap = graph.record(p.name, capacity);
      } catch (const GraphError& e) {
        yaml::fail(p.where, std::string("record: ") + e.what());
      }
    }
    if (rate_hz_ == 0) rate_hz_ = fastest > 0 ? fastest : 1.0;
    period_ns_ = std::max<std::int64_t>(1, std::llround(1e9 / rate_hz_));
  }

  void start(const RunView&) override {
    const fs::path path(path_);
    std::error_code ec;
    if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
    file_.reset(std::fopen(path_.c_str(), "w"));
    if (!file_) throw ConfigError("record: cannot open '" + path_ + "' for writing");
  }

  void poll() override { drain(false); }

  void stop() noexcept override {
    try {
      drain(true);
    } catch (...) {
      // Out of memory while flushing: nothing more can be saved.
    }
    file_.reset();
  }

  std::vector<std::string> report() const override {
    std::vector<std::string> lines;
    for (const Port& p : ports_) {
      if (p.tap && p.tap->dropped() > 0) {
        lines.push_back("record " + p.name + ": " + std::to_string(p.tap->dropped()) +
                        " samples dropped (queue full)");
      }
    }
    if (!path_.empty() && rows_ > 0) {
      lines.push_back("record: " + std::to_string(rows_) + " rows written to " + path_);
    }
    return lines;
  }

 private:
  struct Port {
    std::string name;
    SourceLocation where;
    std::unique_ptr<RecordingTap> tap;
    std::deque<TapRow> pending;     // taken from the tap, not yet older than the next row
    std::optional<TapRow> current;  // newest sample at or before the last row written
    std::vector<std::string> names;
    bool named = false;
  };

  // Takes every queued sample, then writes the rows whose time every port
  // has passed (all rows up to the newest sample at the end).
  void drain(bool final) {
    if (!file_) return;
    std::int64_t newest = -1;
    for (Port& p : ports_) {
      TapRow row;
      while (p.tap->pop(row, !p.named)) {
        if (!p.named) {
          p.names = row.names;
          p.named = true;
        }
        p.pending.push_back(std::move(row));
        row = TapRow{};
      }
      if (!p.pending.empty()) newest = std::max(newest, p.pending.back().stamp_ns);
    }
    for (;;) {
      const std::int64_t t = next_row_ * period_ns_;
      bool ready = true;
      for (const Port& p : ports_) {
        const bool passed = !p.pending.empty() && p.pending.back().stamp_ns > t;
        ready = ready && passed;
      }
      if (final) ready = newest >= t;
      if (!ready) break;
      if (!header_written_) {
        // Columns of a port that has produced nothing yet are unknown: wait,
        // unless this is the end of the run.
        bool all_named = true;
        for (const Port& p : ports_) all_named = all_named && p.named;
        if (!all_named && !final) break;
        write_header();
      }
      write_row(t);
      ++next_row_;
    }
    std::fflush(file_.get());
  }

  void write_header() {
    std::fputs("t", file_.get());
    for (const Port& p : ports_) {
      std::fprintf(file_.get(), ",%s.seq", p.name.c_str());
      for (const auto& n : p.names) std::fprintf(file_.get(), ",%s.%s", p.name.c_str(), n.c_str());
    }
    std::fputc('\n', file_.get());
    header_written_ = true;
  }

  void write_row(std::int64_t t) {
    std::fprintf(file_.get(), "%.9f", static_cast<double>(t) * 1e-9);
    for (Port& p : ports_) {
      while (!p.pending.empty() && p.pending.front().stamp_ns <= t) {
        p.current = std::move(p.pending.front());
        p.pending.pop_front();
      }
      if (p.current) {
        std::fprintf(file_.get(), ",%llu", static_cast<unsigned long long>(p.current->seq));
        for (double x : p.current->values) std::fprintf(file_.get(), ",%.17g", x);
      } else {
        std::fputc(',', file_.get());
        for (std::size_t i = 0; i < p.names.size(); ++i) std::fputc(',', file_.get());
      }
    }
    std::fputc('\n', file_.get());
    ++rows_;
  }

  std::string path_;
  double rate_hz_ = 0;
  std::int64_t period_ns_ = 1;
  std::vector<Port> ports_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_{nullptr, &std::fclose};
  std::int64_t next_row_ = 0;
  std::uint64_t rows_ = 0;
  bool header_written_ = false;
};

}  // namespace

ServiceType recording_service_type() {
  return ServiceType{nullptr, "record",
                     "writes chosen output ports to one CSV at a chosen rate (non-real-time side)",
                     [](const ServiceSection& s) { return std::make_unique<RecordingService>(s); }};
}

}  // namespace ganglion
