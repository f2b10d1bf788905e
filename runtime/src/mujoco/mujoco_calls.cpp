#include "biped/mujoco/mujoco_calls.hpp"

#include <mujoco/mujoco.h>

#include <array>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "bipedgen/common/input_error.hpp"

namespace biped {

void MujocoModelDeleter::operator()(mjModel* m) const { mj_deleteModel(m); }
void MujocoDataDeleter::operator()(mjData* d) const { mj_deleteData(d); }

DataHandle make_data(const mjModel* m) { return DataHandle(mj_makeData(m)); }

ModelHandle load_mjcf(const std::string& name, const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();  // large: not on the stack
  mj_defaultVFS(vfs.get());
  const int slot =
      mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) == 0 ? mj_findFileVFS(vfs.get(), name.c_str()) : -1;
  if (slot < 0) throw std::runtime_error("MuJoCo: cannot make a virtual file for " + name);
  std::memcpy(vfs->filedata[slot], xml.data(), xml.size());
  std::array<char, 1000> error{};
  mjModel* m = mj_loadXML(name.c_str(), vfs.get(), error.data(), static_cast<int>(error.size()));
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error("MuJoCo cannot load " + name + ": " + error.data());
  return ModelHandle(m);
}

void mass_and_bias(const mjModel* m, mjData* d, std::span<double> M, std::span<double> bias) {
  if (M.size() != static_cast<size_t>(m->nv) * m->nv || bias.size() != static_cast<size_t>(m->nv))
    throw bipedgen::InternalError("mass_and_bias: M needs nv x nv and bias nv entries");
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);
  mj_comVel(m, d);
  mj_fullM(m, M.data(), d->qM);
  mj_rne(m, d, 0, bias.data());
}

}  // namespace biped
