ganglion: 1
plugins: [ganglion_test_plugin]
threads:
  control: {rate_hz: 1000}
components:
  g1: {type: test.gain}
  g2: {type: test.gain}
connections:
  - g1.out -> g2.in
  - g2.out -> g1.in
