components:
  a: {include: include_cycle_a.yaml}
