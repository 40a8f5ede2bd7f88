# kinematics: the component classes (a library tests link directly) and the
# ganglion_kinematics plugin that exports them.
ganglion_add_role(kinematics SOURCES forward_kinematics.cpp)
