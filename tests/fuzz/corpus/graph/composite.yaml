# Composites inline and included, nested two deep, with overrides.
ganglion: 1
plugins: [ganglion_test_plugin]
threads:
  control: {rate_hz: 1000}
  slow: {rate_hz: 100, priority: 0, cpu: -1}
components:
  src: {type: test.counter, thread: control}
  chain:
    include: chain.yaml
    thread: control
    set: {g2.gain: -1.5}
  nested:
    thread: slow
    composite:
      components:
        inner: {include: chain.yaml}
        after: {type: test.gain, params: {gain: 10}}
      connections:
        - inner.out -> after.in
      expose: {in: inner.in, out: after.out}
  sink: {type: test.sink, thread: slow}
connections:
  - src.out -> chain.in
  - chain.out -> nested.in [queue(16)]
  - {from: nested.out, to: sink.in, policy: latest}
