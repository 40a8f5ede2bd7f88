# Plugins that bridge to other systems. (plugins/template is built out of
# tree against the installed package, see tests in scripts/test.sh.)
if(GANGLION_WITH_MUJOCO)
  add_subdirectory(mujoco)
endif()
if(GANGLION_WITH_DDS)
  add_subdirectory(dds)
endif()
