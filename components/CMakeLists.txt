# Standard components, one folder per role. Each role is a library of
# component classes (linked by tests and apps).
foreach(role sim controllers planners supervisors)
  add_subdirectory(${role})
endforeach()
