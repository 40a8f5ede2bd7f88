# Three rate groups on the wall clock: a 1 kHz control loop, a 100 Hz
# planner and a 10 Hz supervisor, with cross-group latest-value connections.
#   ganglion run configs/rt_example.yaml --duration 5     (Ctrl-C stops it cleanly)
ganglion: 1
plugins: [ganglion_sim, ganglion_controllers, ganglion_planners, ganglion_supervisors]
threads:
  control: {rate_hz: 1000, priority: 80, cpu: 1}
  planner: {rate_hz: 100, priority: 60, cpu: 0}
  supervisor: {rate_hz: 10}
components:
  plant:
    type: sim.point_mass
    thread: control
    params: {mass: 1.0, initial_position: [0.0, 0.0, 0.0]}
  pd:
    type: controllers.pd
    thread: control
    params: {kp: [100, 100, 100], kd: [20, 20, 20]}
  reference:
    type: planners.step
    thread: planner
    params: {initial: [0, 0, 0], final: [0.1, -0.2, 0.3], step_time: 0.5}
  monitor:
    type: supervisors.state_monitor
    thread: supervisor
    params: {position_limit: 0.5, velocity_limit: 2.0, stale_after: 0.2}
connections:
  - plant.state -> pd.state
  - reference.reference -> pd.reference       # 100 Hz -> 1 kHz: newest complete sample
  - pd.effort -> plant.effort
  - plant.state -> monitor.state              # 1 kHz -> 10 Hz
