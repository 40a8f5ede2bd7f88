ganglion: 1
threads:
  control: {rate_hz: -5}
