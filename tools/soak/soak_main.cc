// avalon-soak: a long run that looks for leaks, drift and NaN (docs/reliability.md, "Soak").
//
//   nice avalon-soak --seconds 3600 --assets assets > soak.txt
//
// Two workloads take turns until the wall-clock budget is spent:
//   - the docking mission loop: the scenarios named by --scenario (default: the aligned approach
//     and the whole release-and-depart mission), each built, run to its end and torn down, again
//     and again; every run must pass its own criteria;
//   - a fleet of --fleet vehicles (REMUS 100, Prestero 2001) in one HydrodynamicsFleet, each
//     circling at its own depth (a held thrust, a rudder angle, and a vertical force that holds
//     the depth) in a current with a Gauss-Markov variation, for --fleet-chunk simulated seconds
//     per turn; the fleet world lives for the whole soak.
// It prints a line per turn and, at the end, the resident set size (VmRSS) after the warm-up and
// at the end, its growth, the largest state seen (speed, angular rate, depth error, distance from
// the start) and the count of non-finite states. Exit status 0 when the growth is within
// --max-growth-kb, no state was non-finite and every docking run passed; 1 otherwise; 2 for bad
// input.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <btBulletDynamicsCommon.h>
#include <CLI/CLI.hpp>

#include "avalon/frames.h"
#include "avalon/hydrodynamics_fleet.h"
#include "avalon/scenario/runner.h"
#include "avalon/scenario/scenario.h"
#include "avalon/vehicle_file.h"
#include "avalon/vehicle_state.h"
#include "avalon/water.h"

namespace {

using Clock = std::chrono::steady_clock;

// Resident set size of this process [kB], from /proc/self/status (Linux); -1 if unreadable.
long ResidentKb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      long kb = -1;
      status >> kb;
      return kb;
    }
    status.ignore(1 << 12, '\n');
  }
  return -1;
}

bool Finite(const avalon::VehicleState& s) {
  return s.p_WoO_W.allFinite() && s.nu.allFinite() && s.R_WS.allFinite();
}

// The largest state seen, over every vehicle and every check.
struct Extremes {
  double speed = 0;         ///< |v| of O over ground [m/s]
  double angular_rate = 0;  ///< |ω| [rad/s]
  double depth_error = 0;   ///< fleet: |depth − commanded depth| [m]
  double distance = 0;      ///< fleet: horizontal distance from the start [m]
  long long non_finite = 0;

  void Take(const avalon::VehicleState& s) {
    if (!Finite(s)) {
      ++non_finite;
      return;
    }
    speed = std::max(speed, s.nu.head<3>().norm());
    angular_rate = std::max(angular_rate, s.nu.tail<3>().norm());
  }
};

// A fleet of circling REMUS 100s in a Bullet world of their own, z up (W: x east, y north).
class FleetWorld {
 public:
  FleetWorld(const avalon::VehicleModel& model, int count, std::uint64_t seed)
      : dispatcher_(&config_),
        world_(&dispatcher_, &broadphase_, &solver_, &config_),
        model_(model) {
    world_.setGravity(btVector3(0, 0, btScalar(-9.81)));
    avalon::WaterSettings w;
    w.density = 1030;  // Prestero 2001, Table 2.7
    w.east_hint_W = avalon::Vector3(1, 0, 0);
    w.current.profile = {{0.0, avalon::Vector3(0.3, 0.1, 0.0)},
                         {100.0, avalon::Vector3(-0.1, 0.2, 0.0)}};
    w.current.variation.enabled = true;
    w.current.variation.sigma_ned = avalon::Vector3(0.1, 0.1, 0.01);
    w.current.variation.time_constant = 120;
    w.current.variation.seed = seed;
    water_ = std::make_unique<avalon::Water>(w, avalon::Vector3(0, 0, -9.81));
    world_.addAction(water_.get());
    fleet_ = std::make_unique<avalon::HydrodynamicsFleet>(model, *water_);

    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    shape_ = std::make_unique<btSphereShape>(btScalar(0.2));
    for (int i = 0; i < count; ++i) {
      const avalon::Vector3 p_ned(30.0 * (i % 10), 30.0 * (i / 10), 20 + 0.5 * i);
      const avalon::Matrix3 R_WS =
          water_->ned().R_WN() * avalon::RotationFromEuler({0, 0, 3.0 * u(rng)});
      const avalon::Matrix3 R_WB = R_WS * model.R_BS.transpose();
      btTransform X_WB;
      X_WB.setBasis(avalon::ToBullet(R_WB));
      X_WB.setOrigin(avalon::ToBullet(
          avalon::Vector3(water_->ned().PositionWorld(p_ned) - R_WB * model.p_BoO_B())));
      btRigidBody::btRigidBodyConstructionInfo info(btScalar(model.mass.mass), nullptr,
                                                    shape_.get(), btVector3(1, 1, 1));
      info.m_startWorldTransform = X_WB;
      bodies_.push_back(std::make_unique<btRigidBody>(info));
      btRigidBody* body = bodies_.back().get();
      body->setLinearVelocity(avalon::ToBullet(avalon::Vector3(R_WS.col(0) * 1.0)));
      // No collisions: the soak is about the hydrodynamics, the vehicles are 30 m apart.
      world_.addRigidBody(body, 0, 0);
      const int index = fleet_->Add(body);
      fleet_->SetControl(index, avalon::kRudder, 0.1 * (1 + 0.5 * u(rng)));
      start_ned_.push_back(p_ned);
      depth_.push_back(p_ned.z());
    }
    world_.addAction(fleet_.get());
  }
  ~FleetWorld() {
    world_.removeAction(fleet_.get());
    fleet_.reset();
    for (auto& b : bodies_) world_.removeRigidBody(b.get());
    world_.removeAction(water_.get());
  }

  // Advances `seconds` at 240 substeps per second; between frames of 0.1 s each vehicle's depth
  // keeper updates its held wrench: Prestero's 3.86 N of thrust (1.54 m/s) and a vertical force,
  // in NED, that cancels the net buoyancy B − W and a PD term on the depth error.
  void Advance(double seconds, Extremes* extremes) {
    const double frame = 0.1, substep = 1.0 / 240.0;
    const double net_up =
        (water_->density() * model_.hydrostatics.displaced_volume - model_.mass.mass) *
        water_->gravity_magnitude();
    for (double t = 0; t < seconds; t += frame) {
      world_.stepSimulation(btScalar(frame), 30, btScalar(substep));
      for (int i = 0; i < fleet_->size(); ++i) {
        const avalon::VehicleState s = fleet_->state(i);
        extremes->Take(s);
        if (!Finite(s)) continue;
        const double error = s.depth - depth_[size_t(i)];
        const double w_down = (s.R_NS * s.nu.head<3>()).z();
        const double f_down = net_up - 20.0 * error - 40.0 * w_down;
        avalon::Wrench wrench;
        wrench.force = avalon::Vector3(3.86, 0, 0) +
                       s.R_NS.transpose() * avalon::Vector3(0, 0, std::clamp(f_down, -50.0, 50.0));
        wrench.moment = avalon::Vector3::Zero();
        fleet_->SetWrench(i, wrench);
        extremes->depth_error = std::max(extremes->depth_error, std::abs(error));
        extremes->distance =
            std::max(extremes->distance, (s.position_ned - start_ned_[size_t(i)]).head<2>().norm());
      }
    }
    simulated_ += seconds;
  }
  double simulated() const { return simulated_; }

 private:
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_;
  avalon::VehicleModel model_;
  std::unique_ptr<avalon::Water> water_;
  std::unique_ptr<avalon::HydrodynamicsFleet> fleet_;
  std::unique_ptr<btCollisionShape> shape_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<avalon::Vector3> start_ned_;
  std::vector<double> depth_;
  double simulated_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "avalon-soak: the docking mission loop and a fleet in a Gauss-Markov current, for a "
      "wall-clock budget; reports resident memory growth, the largest state and any NaN."};
  double seconds = 3600, warmup = 300, fleet_chunk = 60, max_growth_kb = 1024;
  int fleet_size = 100;
  std::string assets = AVALON_SOAK_ASSETS_DIR;
  std::vector<std::string> scenarios = {"aligned_approach.toml", "release_and_depart.toml"};
  app.add_option("--seconds", seconds, "wall-clock budget [s]")->check(CLI::PositiveNumber);
  app.add_option("--warmup", warmup, "wall-clock warm-up before the first memory reading [s]")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--assets", assets, "the assets folder (vehicles/, scenarios/, meshes/)");
  app.add_option("--scenario", scenarios, "scenario files under assets/scenarios, run in turn");
  app.add_option("--fleet", fleet_size, "vehicles in the fleet")->check(CLI::Range(1, 100000));
  app.add_option("--fleet-chunk", fleet_chunk, "simulated fleet seconds per turn")
      ->check(CLI::PositiveNumber);
  app.add_option("--max-growth-kb", max_growth_kb, "resident growth allowed after warm-up [kB]");
  CLI11_PARSE(app, argc, argv);

  try {
    const auto start = Clock::now();
    const auto elapsed = [&] {
      return std::chrono::duration<double>(Clock::now() - start).count();
    };
    FleetWorld fleet(avalon::LoadVehicleModel(assets + "/vehicles/remus100.toml"), fleet_size, 7);
    Extremes docking_extremes, fleet_extremes;
    long long runs = 0, failed_runs = 0;
    long warm_kb = -1, peak_kb = 0;
    double warm_at = 0;
    std::printf("avalon-soak: %.0f s budget, warm-up %.0f s, fleet of %d, scenarios:", seconds,
                warmup, fleet_size);
    for (const std::string& s : scenarios) std::printf(" %s", s.c_str());
    std::printf("\n%8s %6s %10s %10s %8s %s\n", "wall[s]", "runs", "fleet_t[s]", "rss[kB]",
                "nonfin", "last run");
    std::fflush(stdout);
    size_t next = 0;
    while (elapsed() < seconds) {
      // One docking mission run, start to end, world built and torn down.
      const std::string& name = scenarios[next++ % scenarios.size()];
      {
        avalon::ScenarioRunner runner(avalon::LoadScenario(assets + "/scenarios/" + name));
        while (!runner.finished()) {
          runner.Advance(runner.time() + 0.1);
          docking_extremes.Take(runner.dsrv_state());
        }
        const avalon::ScenarioSummary summary = runner.Summary();
        ++runs;
        if (!summary.passed) ++failed_runs;
        std::printf("%8.0f %6lld %10.0f %10ld %8lld %s %s\n", elapsed(), runs, fleet.simulated(),
                    ResidentKb(), docking_extremes.non_finite + fleet_extremes.non_finite,
                    name.c_str(), summary.passed ? "passed" : "FAILED");
      }
      // A turn of the fleet.
      fleet.Advance(fleet_chunk, &fleet_extremes);
      const long kb = ResidentKb();
      peak_kb = std::max(peak_kb, kb);
      if (warm_kb < 0 && elapsed() >= warmup) {
        warm_kb = kb;
        warm_at = elapsed();
      }
      std::fflush(stdout);
    }
    const long end_kb = ResidentKb();
    const double end_at = elapsed();
    if (warm_kb < 0) {
      warm_kb = end_kb;
      warm_at = end_at;
    }
    const long growth = end_kb - warm_kb;
    const long long non_finite = docking_extremes.non_finite + fleet_extremes.non_finite;
    std::printf(
        "\nran %.0f s of wall clock: %lld docking runs (%lld failed), %.0f s of fleet time "
        "(%d vehicles)\n",
        end_at, runs, failed_runs, fleet.simulated(), fleet_size);
    std::printf(
        "resident: %ld kB after warm-up (at %.0f s), %ld kB at the end, growth %ld kB "
        "(allowed %.0f), peak %ld kB\n",
        warm_kb, warm_at, end_kb, growth, max_growth_kb, peak_kb);
    std::printf("largest docking state: speed %.3f m/s, angular rate %.3f rad/s\n",
                docking_extremes.speed, docking_extremes.angular_rate);
    std::printf(
        "largest fleet state: speed %.3f m/s, angular rate %.3f rad/s, depth error "
        "%.3f m, distance from start %.1f m\n",
        fleet_extremes.speed, fleet_extremes.angular_rate, fleet_extremes.depth_error,
        fleet_extremes.distance);
    std::printf("non-finite states: %lld\n", non_finite);
    const bool ok = growth <= max_growth_kb && non_finite == 0 && failed_runs == 0;
    std::printf("%s\n", ok ? "soak: PASSED" : "soak: FAILED");
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "avalon-soak: %s\n", e.what());
    return 2;
  }
}
