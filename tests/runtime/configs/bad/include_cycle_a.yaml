ganglion: 1
threads:
  control: {rate_hz: 1000}
components:
  b: {include: include_cycle_b.yaml}
