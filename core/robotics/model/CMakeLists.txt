# Robot model (immutable structure and parameters), its Data workspace, loaders.
target_sources(ganglion_robotics PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/inertia.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/data.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/urdf_loader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dh_loader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model_file.cpp)
