# supervisors: the component classes (a library tests link directly) and the
# ganglion_supervisors plugin that exports them.
ganglion_add_role(supervisors SOURCES state_monitor.cpp)
