ganglion: 1
plugins: [ganglion_test_plugin]
threads:
  control: {rate_hz: 1000}
components:
  src: {type: test.counter}
  chain: {include: ../good/chain.yaml}
connections:
  - src.out -> chain.input
