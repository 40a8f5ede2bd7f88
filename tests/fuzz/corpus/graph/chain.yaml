# Two gains in series, exposed as one block: in -> g1 -> g2 -> out.
ganglion: 1
plugins: [ganglion_test_plugin]
components:
  g1: {type: test.gain, params: {gain: 2.0}}
  g2: {type: test.gain, params: {gain: 3.0}}
connections:
  - g1.out -> g2.in
expose:
  in: g1.in
  out: g2.out
