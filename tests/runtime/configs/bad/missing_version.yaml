plugins: [ganglion_test_plugin]
threads:
  control: {rate_hz: 1000}
