#include "robotics/model/model_file.hpp"

#include <filesystem>
#include <stdexcept>

#include "robotics/model/dh_loader.hpp"
#include "robotics/model/urdf_loader.hpp"

namespace ganglion {

Model load_model_file(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".urdf") return load_urdf_file(path);
  if (ext == ".yaml" || ext == ".yml") return load_dh_file(path);
  throw std::invalid_argument("robot model '" + path +
                              "': expected a .urdf file or a DH table (.yaml), found extension '" +
                              ext + "'");
}

}  // namespace ganglion
