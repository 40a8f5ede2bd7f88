ganglion: 1
plugins: [ganglion_test_plugin, ganglion_controllers]
threads:
  control: {rate_hz: 1000}
components:
  src: {type: test.counter}
  pd: {type: controllers.pd, params: {kp: [1], kd: [1]}}
connections:
  - src.out -> pd.state
