// A shared library without the ganglion_plugin entry point.
extern "C" int not_a_plugin_answer() {
  return 42;
}
