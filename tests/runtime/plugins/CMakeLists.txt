# Plugins for the loader tests, built into this directory (not the standard
# plugin directory, so `ganglion list` does not show them).
set(dir ${CMAKE_CURRENT_BINARY_DIR})
foreach(p test_plugin abi_mismatch_plugin duplicate_plugin)
  ganglion_add_plugin(ganglion_${p} SOURCES ${p}.cpp NO_INSTALL)
  set_target_properties(ganglion_${p} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${dir})
endforeach()
add_library(ganglion_not_a_plugin MODULE not_a_plugin.cpp)
set_target_properties(ganglion_not_a_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${dir})
# Not a shared library at all.
string(REPEAT "this is a text file, not an ELF shared library\n" 8 garbage)
file(WRITE ${dir}/libganglion_garbage.so "${garbage}")
add_custom_target(ganglion_test_plugins DEPENDS
  ganglion_test_plugin ganglion_abi_mismatch_plugin ganglion_duplicate_plugin ganglion_not_a_plugin)
