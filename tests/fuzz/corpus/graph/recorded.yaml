# Two rate groups recorded into one CSV by the built-in `record` service.
ganglion: 1
plugins: [ganglion_test_plugin]
threads:
  fast: {rate_hz: 1000}
  slow: {rate_hz: 100}
components:
  fast_count: {type: test.counter, thread: fast}
  slow_count: {type: test.counter, thread: slow}
  doubled: {type: test.gain, thread: fast, params: {gain: 2.0}}
connections:
  - fast_count.out -> doubled.in
record:
  file: recorded.csv
  ports: [fast_count.out, slow_count.out, doubled.out]
