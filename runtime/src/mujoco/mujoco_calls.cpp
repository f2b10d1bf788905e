#include "biped/mujoco/mujoco_calls.hpp"

#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <stdexcept>

namespace biped {

mjModel* load_mjcf(const std::string& name, const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();  // large: not on the stack
  mj_defaultVFS(vfs.get());
  const int slot = mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) == 0 ? mj_findFileVFS(vfs.get(), name.c_str()) : -1;
  if (slot < 0) throw std::runtime_error("MuJoCo: cannot make a virtual file for " + name);
  std::memcpy(vfs->filedata[slot], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name.c_str(), vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error("MuJoCo cannot load " + name + ": " + error);
  return m;
}

void mass_and_bias(const mjModel* m, mjData* d, double* M, double* bias) {
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);
  mj_comVel(m, d);
  mj_fullM(m, M, d->qM);
  mj_rne(m, d, 0, bias);
}

}  // namespace biped
