// The plant process's worst case: its parameters (config/plant.yaml's defaults, the applied
// disturbance separate from the declared one), the scale reaching the simulated car, the warning
// when it exceeds the declared bounds, and the adversary built from the tube in force.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "command_helpers.hpp"
#include "config/parameter_file.hpp"
#include "core/model/dubins_car.hpp"
#include "plant/plant_controller.hpp"
#include "plant/plant_settings.hpp"
#include "scenario/scenario_loader.hpp"

namespace vtt::plant_node {
namespace {

using testing::kEpoch;
using testing::kMs;
using testing::make_command;

const std::filesystem::path kPlantYaml =
    std::filesystem::path(VTT_SOURCE_DIR) / "config/plant.yaml";

config::ParameterSet plant_yaml() { return config::load_node_parameters({kPlantYaml}, "/plant"); }

void set(config::ParameterSet& p, const std::string& name, config::ParameterValue value) {
  p.set({name, std::move(value), {"-p", 1, 1}});
}

TEST(WorstCaseSettings, ThePlantYamlDefaultsAreTheWorstCase) {
  const PlantSettings s = plant_settings_from(plant_yaml());
  EXPECT_EQ(s.disturbance_mode, plant::DisturbanceMode::kWorstCase);
  EXPECT_EQ(s.sensor_mode, plant::SensorMode::kCorner);
  EXPECT_EQ(s.applied_disturbance_scale, 1.0);
  // The declared defaults are the same (a parameter file without them).
  const PlantSettings d{};
  EXPECT_EQ(d.disturbance_mode, plant::DisturbanceMode::kWorstCase);
  EXPECT_EQ(d.sensor_mode, plant::SensorMode::kCorner);
  EXPECT_EQ(d.applied_disturbance_scale, 1.0);
  const std::string help = plant_parameters_help();
  for (const char* name :
       {"disturbance_mode", "worst_case", "applied_disturbance_scale", "sensor_mode", "corner"}) {
    EXPECT_NE(help.find(name), std::string::npos) << name;
  }
}

TEST(WorstCaseSettings, TheAppliedDisturbanceIsSeparateFromTheDeclaredOne) {
  config::ParameterSet p = plant_yaml();
  set(p, "applied_disturbance_scale", 5.0);
  set(p, "disturbance_mode", std::string("uniform"));
  set(p, "sensor_mode", std::string("uniform"));
  const PlantSettings s = plant_settings_from(p);
  EXPECT_EQ(s.applied_disturbance_scale, 5.0);
  EXPECT_EQ(s.disturbance_mode, plant::DisturbanceMode::kUniform);
  EXPECT_EQ(s.sensor_mode, plant::SensorMode::kUniform);
  const Scenario scenario = scenario::load_scenario(s.scenario_file);
  const ControllerSettings c = controller_settings(scenario, s);
  EXPECT_EQ(c.applied_disturbance_scale, 5.0);
  EXPECT_EQ(c.sensor_mode, plant::SensorMode::kUniform);
  // What the proof assumes stays the scenario's, in the plant's own re-check too.
  EXPECT_EQ(c.disturbance.dv, scenario.disturbance.dv);
  EXPECT_EQ(c.disturbance.du, scenario.disturbance.du);
  EXPECT_EQ(c.gate.tube.validator.disturbance.dv, scenario.disturbance.dv);
  EXPECT_EQ(c.gate.tube.validator.disturbance.du, scenario.disturbance.du);
}

TEST(WorstCaseSettings, RefusesBadValuesAtTheirLine) {
  const auto fails = [](const std::string& name, config::ParameterValue value) {
    config::ParameterSet p = plant_yaml();
    set(p, name, std::move(value));
    try {
      (void)plant_settings_from(p);
    } catch (const config::ConfigError& e) {
      return std::string(e.what()).find(name) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(fails("disturbance_mode", std::string("gaussian")));
  EXPECT_TRUE(fails("disturbance_mode", std::string("adversarial")));  // no adversary at start
  EXPECT_TRUE(fails("sensor_mode", std::string("centre")));
  EXPECT_TRUE(fails("applied_disturbance_scale", -1.0));
  EXPECT_TRUE(fails("applied_disturbance_scale", std::string("5")));
}

ControllerSettings settings(plant::DisturbanceMode mode, double scale) {
  ControllerSettings s;
  s.gate.controls = {0.2, 1.0, -1.0, 1.0};
  s.gate.tube.validator.disturbance = {0.02, 0.02};
  s.disturbance = {0.02, 0.02};
  s.applied_disturbance_scale = scale;
  s.disturbance_mode = mode;
  s.sensor = {0.02, 0.02, 0.01};
  s.goal = StateBox(Interval(8, 9.5), Interval(0.5, 2.5), Interval::entire());
  s.x0 = Eigen::Vector3d(1.0, 1.0, 1.57);
  return s;
}

/// The true state after 1 s straight ahead at 0.5 m/s (ten 100 ms commands, no gap), with the
/// wide one-box tube installed first.
Eigen::Vector3d drive_straight(PlantController& p) {
  p.on_tube(testing::wide_tube(), kEpoch);
  p.measure();
  for (int k = 0; k < 10; ++k) {
    const std::int64_t start = kEpoch + std::int64_t{k} * 100 * kMs;
    const std::int64_t now = k == 0 ? start : start - 10 * kMs;
    EXPECT_TRUE(p.on_command(make_command(k + 1, 0.5, 0.0, start, 100 * kMs, now), now).accepted());
  }
  p.advance(kEpoch + 1000 * kMs);
  return p.true_state();
}

TEST(AppliedDisturbance, TheScaleReachesTheCarAndIsWarnedAbove1) {
  const Eigen::Vector3d undisturbed = DubinsCar::flow<double>(settings({}, 1).x0, 0.5, 0.0, 1.0);
  double deviation[2] = {};
  for (int i = 0; i < 2; ++i) {
    const double scale = i == 0 ? 1.0 : 5.0;
    // Bang-bang: the same corners for the same seed, so the scale alone makes the difference.
    PlantController p(settings(plant::DisturbanceMode::kBangBang, scale), kEpoch);
    const auto events = p.take_events();
    const bool warned =
        !events.empty() && events[0].warning &&
        events[0].text.find("simulating beyond the declared bounds") != std::string::npos;
    EXPECT_EQ(warned, scale > 1.0) << (events.empty() ? "no event" : events[0].text);
    deviation[i] = (drive_straight(p) - undisturbed).norm();
  }
  EXPECT_GT(deviation[0], 0.0);
  EXPECT_GT(deviation[1], 4.0 * deviation[0]) << deviation[0] << " " << deviation[1];
}

TEST(WorstCasePlant, PushesAwayFromTheCentreOfTheTubeInForce) {
  // The wide tube is one box centred on (0, 0, 0); the car starts at (1, 1, 1.57) driving away
  // from that centre: every corner the adversary picks speeds it up (d = +dv) and turns it
  // further from heading 0 (e = +du). Random corners (no adversary) would average both out.
  PlantController p(settings(plant::DisturbanceMode::kWorstCase, 1.0), kEpoch);
  const Eigen::Vector3d x = drive_straight(p);
  const double travelled = std::hypot(x[0] - 1.0, x[1] - 1.0);
  EXPECT_NEAR(travelled, 0.5 * 1.02, 1e-4);  // the chord of an arc of 0.51 m turning 0.02 rad
  EXPECT_NEAR(x[2], 1.57 + 0.02, 1e-9);
}

TEST(WorstCasePlant, RefusesTheAdversarialModeAndABadScale) {
  EXPECT_THROW(PlantController(settings(plant::DisturbanceMode::kAdversarial, 1.0), kEpoch),
               std::invalid_argument);
  EXPECT_THROW(PlantController(settings(plant::DisturbanceMode::kWorstCase, -1.0), kEpoch),
               std::invalid_argument);
  EXPECT_THROW(PlantController(settings(plant::DisturbanceMode::kWorstCase, NAN), kEpoch),
               std::invalid_argument);
}

}  // namespace
}  // namespace vtt::plant_node
