# Runtime test suites, mirroring core/runtime.
