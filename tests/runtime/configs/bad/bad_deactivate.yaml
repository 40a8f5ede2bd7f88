ganglion: 1
plugins: [ganglion_test_plugin]
threads:
  control: {rate_hz: 1000}
components:
  counter: {type: test.counter}
  planner: {type: test.bad_deactivate}
