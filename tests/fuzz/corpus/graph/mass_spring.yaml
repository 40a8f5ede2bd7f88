# The mass-spring-damper (Ogata 2010): a PD controller on a point mass, stepped
# from 0 to 0.1 m. kd = 2 zeta sqrt(kp m): here zeta = 1 (critical damping).
#   ganglion run configs/mass_spring.yaml --deterministic --duration 3
ganglion: 1
plugins: [ganglion_sim, ganglion_controllers, ganglion_planners]
threads:
  control: {rate_hz: 1000}
components:
  plant:
    type: sim.point_mass
    params: {mass: 1.0, initial_position: [0.0]}
  pd:
    type: controllers.pd
    params: {kp: [100.0], kd: [20.0]}
  reference:
    type: planners.step
    params: {initial: [0.0], final: [0.1], step_time: 0.0}
connections:
  - plant.state -> pd.state
  - reference.reference -> pd.reference
  - pd.effort -> plant.effort
