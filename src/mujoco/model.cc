#include "gaitlab/mujoco/model.h"

#include <array>
#include <cstring>
#include <stdexcept>

namespace gaitlab::mujoco {

namespace {
struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};
}  // namespace

Model Model::from_xml_string(std::string_view xml) {
  // MuJoCo 2.2.2 compiles MJCF only from a (virtual) file: put the text in a VFS.
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  static constexpr const char* kName = "gaitlab_model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo could not load the model: the VFS refused the MJCF text");
  }
  const int index = mj_findFileVFS(vfs.get(), kName);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  std::array<char, 1024> error{};
  mjModel* m = mj_loadXML(kName, vfs.get(), error.data(), static_cast<int>(error.size()));
  if (!m) throw std::runtime_error(std::string("MuJoCo could not load the model: ") + error.data());
  return Model(m);
}

Model Model::from_file(const std::string& path) {
  std::array<char, 1024> error{};
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error.data(), static_cast<int>(error.size()));
  if (!m) {
    throw std::runtime_error("MuJoCo could not load " + path + ": " + std::string(error.data()));
  }
  return Model(m);
}

}  // namespace gaitlab::mujoco
