// avalon-scripted-flight (a test program, not installed): flies MovingTargetHandFlight through
// the window's input path (DemoSession, scripted_flight.h) for 16 s and writes what the window
// writes on exit: OUT_DIR/telemetry.csv and OUT_DIR/flight_recording.txt. replay_test.cmake then
// replays the recording through avalon-sim and the headless demo.
//
//   avalon-scripted-flight OUT_DIR
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "avalon/scenario/flight_recording.h"
#include "avalon/scenario/scenario.h"
#include "demo_session.h"
#include "output/safe_output.h"
#include "scripted_flight.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: avalon-scripted-flight OUT_DIR\n";
    return 2;
  }
  try {
    const std::filesystem::path out = argv[1];
    std::filesystem::create_directories(out);
    const std::string scenario = std::string(AVALON_ASSETS_DIR) + "/scenarios/moving_target.toml";
    avalon::DemoSession session(avalon::LoadScenario(scenario));
    avalon::OutputFile telemetry(out / "telemetry.csv");
    session.runner().SetTelemetry(&telemetry.stream());
    avalon::FlyScript(&session, avalon::MovingTargetHandFlight(), 16.0);
    telemetry.Commit();
    avalon::OutputFile recording(out / "flight_recording.txt");
    avalon::WriteFlightRecording(session.Recording(scenario), recording.stream());
    recording.Commit();
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "avalon-scripted-flight: " << e.what() << "\n";
    return 2;
  }
}
