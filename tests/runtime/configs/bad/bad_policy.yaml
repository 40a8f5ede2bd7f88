ganglion: 1
plugins: [ganglion_test_plugin]
threads:
  control: {rate_hz: 1000}
components:
  src: {type: test.counter}
  sink: {type: test.sink}
connections:
  - src.out -> sink.in [queue(0)]
