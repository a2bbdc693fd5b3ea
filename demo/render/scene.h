// What the renderer draws: meshes, objects placed in the world, and floodlights attached to them.
// Built once by the app; each frame it only updates object poses. CPU-side only (no OpenGL), so a
// scene can be built and tested without a context.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "render/mesh.h"

namespace avalon {

/// Index of a mesh in a RenderScene.
using MeshId = std::size_t;
/// Index of an object in a RenderScene.
using ObjectId = std::size_t;

/// Surface appearance: Lambert diffuse plus a little Blinn-Phong specular.
struct Material {
  Eigen::Vector3f albedo{0.6f, 0.6f, 0.6f};  ///< diffuse reflectance, linear RGB in [0, 1]
  float specular = 0.15f;                    ///< specular reflectance in [0, 1]
  float shininess = 24.0f;                   ///< Blinn-Phong exponent, > 0
  float emissive = 0.0f;                     ///< self-illumination as a fraction of albedo (lamps)
};

/// A mesh instance. X_WO is the pose of the object frame O in the world W [m]; the mesh is drawn
/// in O after scaling by scale (per axis, dimensionless).
struct RenderObject {
  MeshId mesh = 0;
  Material material;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  bool visible = true;
};

/// A floodlight (spot light) fixed to an object: it moves with the object's pose.
struct SpotLight {
  ObjectId parent = 0;                                     ///< object the light is mounted on
  Eigen::Vector3d p_OoL_O = Eigen::Vector3d::Zero();       ///< lamp position in O [m]
  Eigen::Vector3d direction_O = Eigen::Vector3d::UnitX();  ///< beam axis in O (normalised on use)
  Eigen::Vector3f colour{1.0f, 0.95f, 0.85f};              ///< linear RGB intensity (1 ≈ full)
  double inner_angle = 0.35;  ///< half-angle of the full-intensity core of the beam [rad]
  double outer_angle = 0.6;   ///< half-angle where the beam has faded to zero [rad], > inner
  double range = 25.0;        ///< distance at which the inverse-square falloff halves [m], > 0
};

/// Many copies of one mesh in one material, drawn with one instanced draw call: the instructor
/// station's remote entities. Each copy is a rigid pose X_WO [m] (no scale).
struct InstanceBatch {
  MeshId mesh = 0;
  Material material;
  std::vector<Eigen::Isometry3f> X_WO;
};

/// The world's geometry for the renderer. The world may be z-up or y-up: up_W declares which.
class RenderScene {
 public:
  /// The renderer can shade at most this many spot lights at once.
  static constexpr std::size_t kMaxLights = 4;

  /// @param up_W unit "up" of the world (opposite to gravity); normalised here.
  explicit RenderScene(const Eigen::Vector3d& up_W = Eigen::Vector3d::UnitZ());
  /// A copy is a new scene (new uid()): a renderer uploads its meshes afresh.
  RenderScene(const RenderScene& other);
  RenderScene& operator=(const RenderScene& other);
  RenderScene(RenderScene&&) = default;
  RenderScene& operator=(RenderScene&&) = default;

  /// Unique per scene object, so a renderer drawing several scenes knows which meshes it holds.
  std::uint64_t uid() const { return uid_; }

  MeshId AddMesh(MeshData mesh);
  /// Throws std::out_of_range for an unknown mesh.
  ObjectId AddObject(MeshId mesh, const Material& material,
                     const Eigen::Isometry3d& X_WO = Eigen::Isometry3d::Identity());
  /// Throws std::out_of_range for an unknown parent or std::length_error beyond kMaxLights.
  std::size_t AddSpotLight(const SpotLight& light);

  /// Sets the pose of object O in the world; call each frame for moving bodies. Never throws:
  /// an unknown id or a non-finite pose is ignored (the object keeps its last pose).
  void SetPose(ObjectId id, const Eigen::Isometry3d& X_WO);
  /// The same pose from a rotation R_WO and a position p_WoOo_W [m].
  void SetPose(ObjectId id, const Eigen::Matrix3d& R_WO, const Eigen::Vector3d& p_WoOo_W);
  void SetScale(ObjectId id, const Eigen::Vector3d& scale);
  void SetVisible(ObjectId id, bool visible);

  /// A new, empty batch of copies of mesh. Throws std::out_of_range for an unknown mesh.
  std::size_t AddInstanceBatch(MeshId mesh, const Material& material);
  /// The copies' poses in W, replacing the last ones (none: nothing drawn). Non-finite poses
  /// are left out. Never throws for a known batch (std::out_of_range otherwise).
  void SetInstances(std::size_t batch, const std::vector<Eigen::Isometry3f>& X_WO);
  const std::vector<InstanceBatch>& instance_batches() const { return batches_; }

  const Eigen::Vector3d& up_W() const { return up_W_; }
  const std::vector<MeshData>& meshes() const { return meshes_; }
  const std::vector<RenderObject>& objects() const { return objects_; }
  const RenderObject& object(ObjectId id) const { return objects_.at(id); }
  const std::vector<SpotLight>& lights() const { return lights_; }
  /// World position [m] and unit beam direction of light i for the current parent pose.
  Eigen::Vector3d LightPosition_W(std::size_t i) const;
  Eigen::Vector3d LightDirection_W(std::size_t i) const;

 private:
  static std::uint64_t NextUid();

  std::uint64_t uid_;
  Eigen::Vector3d up_W_;
  std::vector<MeshData> meshes_;
  std::vector<RenderObject> objects_;
  std::vector<SpotLight> lights_;
  std::vector<InstanceBatch> batches_;
};

}  // namespace avalon
