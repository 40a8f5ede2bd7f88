ganglion: 1
plugins: [ganglion_test_plugin]
threads:
  control: {rate_hz: 1000}
components:
  src: {type: test.counter}
record:
  file: x.csv
  ports: [src.out, src.outt]
