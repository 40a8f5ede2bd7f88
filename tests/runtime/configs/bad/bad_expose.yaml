ganglion: 1
plugins: [ganglion_test_plugin]
threads:
  control: {rate_hz: 1000}
components:
  block:
    composite:
      components:
        g: {type: test.gain}
      expose:
        out: gg.out
