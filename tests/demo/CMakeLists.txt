ganglion_add_test(NAME demo_mass_spring_test SOURCES mass_spring_test.cpp
  LIBS ganglion_demo_mass_spring LABELS rt)
