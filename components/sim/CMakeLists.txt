# sim: the component classes (a library tests link directly) and the
# ganglion_sim plugin that exports them.
ganglion_add_role(sim SOURCES point_mass.cpp)
