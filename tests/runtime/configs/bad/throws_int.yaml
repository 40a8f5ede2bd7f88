ganglion: 1
plugins: [ganglion_test_plugin]
threads:
  control: {rate_hz: 1000}
components:
  odd: {type: test.throws_int}
