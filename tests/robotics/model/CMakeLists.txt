ganglion_add_test(NAME robotics_model_model_test
  SOURCES model_test.cpp
  LIBS ganglion::robotics
  LABELS robotics)
ganglion_add_test(NAME robotics_model_loaders_test
  SOURCES dh_loader_test.cpp urdf_loader_test.cpp
  LIBS ganglion::robotics
  LABELS robotics)
target_compile_definitions(robotics_model_loaders_test PRIVATE
  GANGLION_MODELS_DIR="${GANGLION_MODELS_DIR}")
target_include_directories(robotics_model_loaders_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
