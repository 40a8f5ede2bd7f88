ganglion: 1
plugins: [ganglion_no_such_plugin]
threads:
  control: {rate_hz: 1000}
components: {}
