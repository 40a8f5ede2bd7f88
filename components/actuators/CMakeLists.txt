# actuators: the component classes (a library tests link directly) and the
# ganglion_actuators plugin that exports them.
ganglion_add_role(actuators SOURCES limits.cpp)
