ganglion: 1
plugins: [ganglion_test_plugin]
threads:
  control: {rate_hz: 1000}
  planner: {rate_hz: 100}
components:
  src: {type: test.counter, thread: contrl}
