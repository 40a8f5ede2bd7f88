# sensors: the component classes (a library tests link directly) and the
# ganglion_sensors plugin that exports them.
ganglion_add_role(sensors SOURCES encoder.cpp)
