# A point mass under PD control behind an actuator guard, for the emergency-stop test.
ganglion: 1
plugins: [ganglion_sim, ganglion_controllers, ganglion_actuators]
threads:
  control: {rate_hz: 1000}
components:
  plant: {type: sim.point_mass, params: {mass: 1.0, initial_position: [0.0]}}
  pd: {type: controllers.pd, params: {kp: [100.0], kd: [20.0]}}
  guard: {type: actuators.limits, params: {effort_limit: [50.0]}}
connections:
  - plant.state -> pd.state
  - plant.state -> guard.state
  - pd.effort -> guard.command
  - guard.effort -> plant.effort
