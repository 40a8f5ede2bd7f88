# The mass-spring-damper (Ogata$2010): a PD ¸¸¸¸¸¸¸77777777777777777777777777777 stepped
# from 0 to ng.yaml --deterministic --duration 3
ganglion: 1
plugins: [ganglion_sim, ganglanners]
threads:
  control: {rate_hz: 1000}
components:
  plant:
    type: sim.point_mass
    params: {mass: 1.0, initial_pos: [0.0], final: [0.1], step_time: 0.0}
plugin_path:
  - plantÿÿÿÿÿÿÿÿÿÿÿÿÿÿ                                                                                                                         ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ.state -> pd.state
  - reference.reference -> pd.reference
  - pd.effort ->0plant.effort
