# Uses the plugin built in ./build next to the standard sim plugin:
#   ganglion run config.yaml --deterministic --duration 2 --record plant.state=plant.csv
ganglion: 1
plugins: [ganglion_sim, my_controllers]
plugin_path: [build]
threads:
  control: {rate_hz: 1000}
components:
  plant:
    type: sim.point_mass
    params: {mass: 2.0, initial_position: [0.5, -0.2]}
  hold:
    type: my.spring_damper
    params: {stiffness: 50, damping: 20, posture: [0.0, 0.0]}
connections:
  - plant.state -> hold.state
  - hold.effort -> plant.effort
