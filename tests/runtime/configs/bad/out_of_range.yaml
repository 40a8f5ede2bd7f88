ganglion: 1
plugins: [ganglion_test_plugin]
threads:
  control: {rate_hz: 1000}
components:
  src: {type: test.counter}
  g: {type: test.gain, params: {gain: 500}}
connections:
  - src.out -> g.in
