#include "devices/sim/arm_dynamics.h"

#include "devices/sim/exo_arm_mjcf.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

namespace reachstim::sim {
namespace {

constexpr const char* kJointNames[kJointCount] = {"theta_u", "phi_u", "theta_f"};  // Joint order

// Loads an MJCF text through MuJoCo's virtual file system (2.2.2 has no mj_loadXMLString;
// VIRTUAL_PATIENT.md 3.3). mjVFS is ~2 MB, so it lives on the heap.
mjModel* loadFromText(std::string_view xml, char* error, int error_size) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "exo_arm.xml";
#if mjVERSION_HEADER < 300
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    std::snprintf(error, error_size, "could not create the MJCF in the VFS");
    return nullptr;
  }
  const int file = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[file], xml.data(), xml.size());
#else
  mj_addBufferVFS(vfs.get(), name, xml.data(), static_cast<int>(xml.size()));
#endif
  mjModel* model = mj_loadXML(name, vfs.get(), error, error_size);
  mj_deleteVFS(vfs.get());
  return model;
}

}  // namespace

Result<std::unique_ptr<ArmDynamics>> ArmDynamics::create(const SubjectParams& subject, double step_s,
                                                         const std::string& mjcf_path) {
  char error[1000] = "";
  mjModel* model = mjcf_path.empty() ? loadFromText(exoArmMjcf(), error, sizeof error)
                                     : mj_loadXML(mjcf_path.c_str(), nullptr, error, sizeof error);
  if (model == nullptr) {
    return Error{std::string("cannot load the exoskeleton model: ") + error};
  }
  std::unique_ptr<ArmDynamics> arm(new ArmDynamics);
  arm->model_ = model;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const int id = mj_name2id(model, mjOBJ_JOINT, kJointNames[j]);
    if (id < 0) {
      return Error{std::string("the exoskeleton model has no joint ") + kJointNames[j]};
    }
    arm->qpos_adr_[j] = model->jnt_qposadr[id];
    arm->dof_adr_[j] = model->jnt_dofadr[id];
  }
  if (mj_name2id(model, mjOBJ_BODY, "forearm") < 0 || mj_name2id(model, mjOBJ_SITE, "hand_marker") < 0) {
    return Error{"the exoskeleton model needs a body 'forearm' and a site 'hand_marker'"};
  }
  arm->step_s_ = step_s;
  model->opt.timestep = step_s;
  arm->data_ = mj_makeData(model);
  arm->fitToSubject(subject);
  return arm;
}

ArmDynamics::~ArmDynamics() {
  if (data_ != nullptr) {
    mj_deleteData(data_);
  }
  if (model_ != nullptr) {
    mj_deleteModel(model_);
  }
}

void ArmDynamics::fitToSubject(const SubjectParams& s) {
  inertia_ = armInertia(s);
  const int upper = mj_name2id(model_, mjOBJ_BODY, "upper_arm");
  const int fore = mj_name2id(model_, mjOBJ_BODY, "forearm");
  const int marker = mj_name2id(model_, mjOBJ_SITE, "hand_marker");

  // Geometry of equation (1): elbow at -l_u on the upper-arm axis, forearm frame turned by Rz(phi_f),
  // hand marker at -l_f on the forearm axis.
  model_->body_pos[3 * fore + 2] = -s.upper_arm_length_m;
  const double half = 0.5 * s.humeral_rotation_rad;
  const mjtNum quat[4] = {std::cos(half), 0.0, 0.0, std::sin(half)};
  std::memcpy(model_->body_quat + 4 * fore, quat, sizeof quat);
  model_->site_pos[3 * marker + 2] = -s.forearm_length_m;

  auto setBody = [this](int body, const SegmentInertia& seg) {
    model_->body_mass[body] = seg.mass_kg;
    model_->body_ipos[3 * body + 0] = 0.0;
    model_->body_ipos[3 * body + 1] = 0.0;
    model_->body_ipos[3 * body + 2] = -seg.com_m;
    const mjtNum identity[4] = {1, 0, 0, 0};
    std::memcpy(model_->body_iquat + 4 * body, identity, sizeof identity);
    model_->body_inertia[3 * body + 0] = seg.inertia_transverse;
    model_->body_inertia[3 * body + 1] = seg.inertia_transverse;
    model_->body_inertia[3 * body + 2] = seg.inertia_axial;
  };
  setBody(upper, inertia_.upper);
  setBody(fore, inertia_.fore);

  for (std::size_t j = 0; j < kJointCount; ++j) {
    base_damping_[j] = s.passive_damping[j] + s.exo_damping[j];
    model_->dof_damping[dof_adr_[j]] = base_damping_[j];
  }
  mj_setConst(model_, data_);  // subtree masses, inverse weights of the limit constraints
  mj_resetData(model_, data_);
  mj_forward(model_, data_);
}

void ArmDynamics::setState(const JointArray& q, const JointArray& qdot) {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    data_->qpos[qpos_adr_[j]] = q[j];
    data_->qvel[dof_adr_[j]] = qdot[j];
    data_->qfrc_applied[dof_adr_[j]] = 0.0;
  }
  mj_forward(model_, data_);
}

void ArmDynamics::setExtraDamping(const JointArray& damping) {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    model_->dof_damping[dof_adr_[j]] = base_damping_[j] + damping[j];
  }
}

void ArmDynamics::beginStep() {
  mj_step1(model_, data_);
}

Eigen::Matrix3d ArmDynamics::integratorMass() const {
  mjtNum dense[kJointCount * kJointCount];
  mj_fullM(model_, dense, data_->qM);
  Eigen::Matrix3d m;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    for (std::size_t j = 0; j < kJointCount; ++j) {
      m(i, j) = dense[dof_adr_[i] * kJointCount + dof_adr_[j]];
    }
    m(i, i) += step_s_ * model_->dof_damping[dof_adr_[i]];
  }
  return m;
}

Eigen::Vector3d ArmDynamics::smoothForce() const {
  Eigen::Vector3d f;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    f[j] = data_->qfrc_passive[dof_adr_[j]] - data_->qfrc_bias[dof_adr_[j]];
  }
  return f;
}

void ArmDynamics::finishStep(const JointArray& applied) {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    data_->qfrc_applied[dof_adr_[j]] = applied[j];
  }
  mj_step2(model_, data_);
}

JointArray ArmDynamics::angles() const {
  JointArray q{};
  for (std::size_t j = 0; j < kJointCount; ++j) {
    q[j] = data_->qpos[qpos_adr_[j]];
  }
  return q;
}

JointArray ArmDynamics::velocities() const {
  JointArray v{};
  for (std::size_t j = 0; j < kJointCount; ++j) {
    v[j] = data_->qvel[dof_adr_[j]];
  }
  return v;
}

Eigen::Vector3d ArmDynamics::markerPositionFromMujoco() {
  mj_forward(model_, data_);
  const int marker = mj_name2id(model_, mjOBJ_SITE, "hand_marker");
  return {data_->site_xpos[3 * marker], data_->site_xpos[3 * marker + 1], data_->site_xpos[3 * marker + 2]};
}

Eigen::Vector3d ArmDynamics::gravityFromMujoco() {
  mjtNum saved[kJointCount];
  for (std::size_t j = 0; j < kJointCount; ++j) {
    saved[j] = data_->qvel[dof_adr_[j]];
    data_->qvel[dof_adr_[j]] = 0.0;
  }
  mj_forward(model_, data_);
  Eigen::Vector3d g;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    g[j] = -data_->qfrc_bias[dof_adr_[j]];
    data_->qvel[dof_adr_[j]] = saved[j];
  }
  mj_forward(model_, data_);
  return g;
}

}  // namespace reachstim::sim
