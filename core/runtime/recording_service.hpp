#pragma once
/// @file recording_service.hpp
/// The `record` service: writes chosen output ports of a running graph into
/// one CSV file at a chosen rate, from the non-real-time side.
///
/// Config section (top level of a graph config):
/// ```yaml
/// record:
///   file: out/reach.csv      # relative to the working directory; folders are created
///   rate_hz: 100             # rows per simulated/real second (default: fastest tapped group)
///   ports: [robot.state, planner.reference, controller.effort]
/// ```
/// Each port gets a telemetry tap (a wait-free queue filled by its group's
/// thread, drained in poll()). Row k is written for time t_k = k * period
/// (period = round(1e9 / rate_hz) ns) and holds, for every port, the newest
/// sample stamped at or before t_k: columns `t`, then per port `<port>.seq`
/// and one column per scalar field (`<port>.q[0]`, ...), empty until the
/// port's first sample. Values print with %.17g, so a deterministic run
/// writes the same bytes every time. A row is written once every port has a
/// sample newer than t_k (or at stop()), so slow groups are never read
/// ahead of. Samples lost to a full queue are counted and reported; with
/// the driving loops of `ganglion run` (poll at least every 0.25 s) the
/// queues hold half a second and nothing is lost.

#include <memory>

#include "runtime/service.hpp"

namespace ganglion {

/// The built-in service type for the `record` section.
ServiceType recording_service_type();

}  // namespace ganglion
