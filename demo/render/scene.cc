#include "render/scene.h"

#include <atomic>
#include <stdexcept>
#include <utility>

namespace avalon {

std::uint64_t RenderScene::NextUid() {
  static std::atomic<std::uint64_t> next{1};
  return next++;
}

RenderScene::RenderScene(const RenderScene& other)
    : uid_(NextUid()),
      up_W_(other.up_W_),
      meshes_(other.meshes_),
      objects_(other.objects_),
      lights_(other.lights_),
      batches_(other.batches_) {}

RenderScene& RenderScene::operator=(const RenderScene& other) {
  if (this != &other) {
    uid_ = NextUid();
    up_W_ = other.up_W_;
    meshes_ = other.meshes_;
    objects_ = other.objects_;
    lights_ = other.lights_;
    batches_ = other.batches_;
  }
  return *this;
}

RenderScene::RenderScene(const Eigen::Vector3d& up_W) : uid_(NextUid()), up_W_(up_W) {
  if (!up_W_.allFinite() || up_W_.norm() < 1e-9) {
    throw std::invalid_argument("RenderScene: up_W must be a finite non-zero vector");
  }
  up_W_.normalize();
}

MeshId RenderScene::AddMesh(MeshData mesh) {
  meshes_.push_back(std::move(mesh));
  return meshes_.size() - 1;
}

ObjectId RenderScene::AddObject(MeshId mesh, const Material& material,
                                const Eigen::Isometry3d& X_WO) {
  if (mesh >= meshes_.size()) throw std::out_of_range("RenderScene::AddObject: unknown mesh id");
  RenderObject object;
  object.mesh = mesh;
  object.material = material;
  object.X_WO = X_WO;
  objects_.push_back(object);
  return objects_.size() - 1;
}

std::size_t RenderScene::AddInstanceBatch(MeshId mesh, const Material& material) {
  if (mesh >= meshes_.size()) {
    throw std::out_of_range("RenderScene::AddInstanceBatch: unknown mesh id");
  }
  InstanceBatch batch;
  batch.mesh = mesh;
  batch.material = material;
  batches_.push_back(std::move(batch));
  return batches_.size() - 1;
}

void RenderScene::SetInstances(std::size_t batch, const std::vector<Eigen::Isometry3f>& X_WO) {
  std::vector<Eigen::Isometry3f>& poses = batches_.at(batch).X_WO;
  poses.clear();
  for (const Eigen::Isometry3f& X : X_WO) {
    if (X.matrix().allFinite()) poses.push_back(X);
  }
}

std::size_t RenderScene::AddSpotLight(const SpotLight& light) {
  if (light.parent >= objects_.size()) {
    throw std::out_of_range("RenderScene::AddSpotLight: unknown parent object id");
  }
  if (lights_.size() >= kMaxLights) {
    throw std::length_error("RenderScene::AddSpotLight: at most kMaxLights spot lights");
  }
  if (!(light.outer_angle > light.inner_angle) || !(light.range > 0) ||
      light.direction_O.norm() < 1e-9) {
    throw std::invalid_argument(
        "RenderScene::AddSpotLight: need outer_angle > inner_angle, range > 0, non-zero direction");
  }
  lights_.push_back(light);
  return lights_.size() - 1;
}

void RenderScene::SetPose(ObjectId id, const Eigen::Isometry3d& X_WO) {
  if (id >= objects_.size() || !X_WO.matrix().allFinite()) return;
  objects_[id].X_WO = X_WO;
}

void RenderScene::SetPose(ObjectId id, const Eigen::Matrix3d& R_WO,
                          const Eigen::Vector3d& p_WoOo_W) {
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = R_WO;
  X_WO.translation() = p_WoOo_W;
  SetPose(id, X_WO);
}

void RenderScene::SetScale(ObjectId id, const Eigen::Vector3d& scale) {
  if (id >= objects_.size() || !scale.allFinite()) return;
  objects_[id].scale = scale;
}

void RenderScene::SetVisible(ObjectId id, bool visible) {
  if (id < objects_.size()) objects_[id].visible = visible;
}

Eigen::Vector3d RenderScene::LightPosition_W(std::size_t i) const {
  const SpotLight& light = lights_.at(i);
  return objects_[light.parent].X_WO * light.p_OoL_O;
}

Eigen::Vector3d RenderScene::LightDirection_W(std::size_t i) const {
  const SpotLight& light = lights_.at(i);
  return (objects_[light.parent].X_WO.linear() * light.direction_O).normalized();
}

}  // namespace avalon
