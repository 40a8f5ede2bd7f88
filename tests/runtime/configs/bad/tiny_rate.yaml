ganglion: 1
plugins: [ganglion_test_plugin]
threads:
  slow: {rate_hz: 1e-12}
components:
  counter: {type: test.counter, thread: slow}
