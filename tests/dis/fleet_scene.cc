#include "fleet_scene.h"

#include <string>

#include "avalon/vehicle_file.h"

namespace avalon::testing {

DisFleetScene::DisFleetScene(int vehicles, const UdpSettings& udp, bool every_frame) {
  world_.setGravity(btVector3(0, 0, -9.81));
  water_ = std::make_unique<Water>(WaterSettings{}, ToEigen(world_.getGravity()));
  fleet_ = std::make_unique<HydrodynamicsFleet>(
      LoadVehicleModel(std::string(AVALON_ASSETS_DIR) + "/vehicles/remus100.toml"), *water_);
  DisPublisherSettings settings;
  settings.udp = udp;
  publisher_ = std::make_unique<DisPublisher>(settings);
  PlayerSettings player;
  if (every_frame) {
    player.position_threshold = 1e-12;
    player.orientation_threshold = 1e-12;
    player.heartbeat = 1e-9;
  }
  // A 40 × 25 grid, 20 m apart at 30 m depth; body axes FRD (the file's), z down in a z-up world.
  for (int i = 0; i < vehicles; ++i) {
    btRigidBody::btRigidBodyConstructionInfo info(1, nullptr, &shape_);
    info.m_startWorldTransform.setBasis(btMatrix3x3(1, 0, 0, 0, -1, 0, 0, 0, -1));
    info.m_startWorldTransform.setOrigin(
        btVector3(btScalar(20 * (i % 40)), btScalar(20 * (i / 40)), -30));
    bodies_.push_back(std::make_unique<btRigidBody>(info));
    world_.addRigidBody(bodies_.back().get());
    fleet_->Add(bodies_.back().get());
    // Surge 4–12 N, yaw moment ±(0.2–1.0) N·m: circles of some metres to tens of metres.
    const double thrust = 4.0 + 8.0 * double(i % 17) / 16.0;
    const double yaw = (i % 2 ? 1 : -1) * (0.2 + 0.8 * double(i % 13) / 12.0);
    fleet_->SetWrench(i, {Vector3(thrust, 0, 0), Vector3(0, 0, yaw)});
    DisEntitySettings entity;
    entity.id = {1, 2, std::uint16_t(i + 1)};
    entity.type = kDsrvEntityType;
    entity.marking = "AUV-" + std::to_string(i + 1);
    entity.player = player;
    handles_.push_back(publisher_->AddEntity(entity));
  }
  world_.addAction(fleet_.get());
}

DisFleetScene::~DisFleetScene() {
  world_.removeAction(fleet_.get());
  fleet_.reset();
  for (auto& body : bodies_) world_.removeRigidBody(body.get());
}

void DisFleetScene::Frame(double dt) {
  world_.stepSimulation(btScalar(dt), 1, btScalar(dt));
  time_ += dt;
  ++frame_;
  for (int i = 0; i < vehicles(); ++i) {
    if (frame_ <= i % 30) continue;
    VehicleState state = fleet_->state(i);
    state.time = time_;  // the exercise clock: the frames simulated so far
    publisher_->Publish(handles_[std::size_t(i)], state);
  }
}

}  // namespace avalon::testing
