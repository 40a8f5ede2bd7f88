# ganglion_add_plugin(<name> SOURCES <files...> [LIBS <targets...>] [NO_INSTALL])
#
# GANGLION_PLUGIN_VERSION is defined to the calling project's version.
#
# Builds a component plugin: a MODULE library exporting the ganglion_plugin
# entry point (write GANGLION_PLUGIN(describe) in one source), linked against
# ganglion::runtime and ganglion::robotics, with hidden symbol visibility so
# that only the entry point is exported. In the ganglion tree the plugin goes
# to build/lib/ganglion/plugins (found automatically); out of tree it goes to
# the project's build directory (point GANGLION_PLUGIN_PATH or a config's
# plugin_path at it). Installed, unless NO_INSTALL, to
# <libdir>/ganglion/plugins.
function(ganglion_add_plugin name)
  cmake_parse_arguments(P "NO_INSTALL" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} MODULE ${P_SOURCES})
  target_link_libraries(${name} PRIVATE ganglion::runtime ganglion::robotics ${P_LIBS})
  target_compile_features(${name} PRIVATE cxx_std_20)
  if(DEFINED PROJECT_VERSION)
    target_compile_definitions(${name} PRIVATE GANGLION_PLUGIN_VERSION="${PROJECT_VERSION}")
  endif()
  set_target_properties(${name} PROPERTIES
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(DEFINED GANGLION_PLUGIN_OUTPUT_DIR)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GANGLION_PLUGIN_OUTPUT_DIR})
  endif()
  if(COMMAND ganglion_strict_warnings)
    ganglion_strict_warnings(${name})
  endif()
  if(NOT P_NO_INSTALL)
    if(NOT DEFINED GANGLION_PLUGIN_INSTALL_DIR)
      include(GNUInstallDirs)
      set(GANGLION_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/ganglion/plugins)
    endif()
    install(TARGETS ${name} LIBRARY DESTINATION ${GANGLION_PLUGIN_INSTALL_DIR})
  endif()
endfunction()
