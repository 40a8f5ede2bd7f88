# Suites of the bridge plugins, one folder per plugin.
if(GANGLION_WITH_MUJOCO)
  add_subdirectory(mujoco)
endif()
if(GANGLION_WITH_DDS)
  add_subdirectory(dds)
endif()
