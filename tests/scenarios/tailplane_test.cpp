// tests/scenarios/tailplane_test.cpp ↔ scenarios/tailplane_study, steady_flight: the tailplane
// positions of the study, its input checks, and (validation) a coarse-grid trim and linearisation.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/error.hpp"
#include "scenarios/aircraft.hpp"
#include "scenarios/params.hpp"
#include "scenarios/tailplane_figures.hpp"
#include "scenarios/tailplane_study.hpp"
#include "support/config_error.hpp"

using namespace gyro;
using namespace gyro::scenarios;

namespace {
const std::string kStudy = std::string(GYRO_SOURCE_DIR) + "/scenarios/tailplane_study.toml";

using test::config_error;

const actuator::SurfacePanel* panel(const Aircraft& a, const std::string& name) {
  for (const auto& p : a.surfaces)
    if (p.name == name) return &p;
  return nullptr;
}
}  // namespace

// The seed's four configurations: as built; raised half-way to the propeller hub's height; level with
// it; removed. Every panel named "tailplane…" (the end-plate fins too) moves by the same height.
TEST(TailplaneStudy, ConfigurationsMoveTheTailplane) {
  toml::table t = load_toml(kStudy);
  const TailplaneStudySpec spec = read_tailplane_study(t, kStudy);
  const Aircraft& a = spec.aircraft;
  const double z_tail = panel(a, "tailplane left")->root_m.z(), z_hub = a.propeller.hub_m.z();
  const double z_fin = panel(a, "tailplane fin left")->tip_m.z();
  ASSERT_LT(z_tail, z_hub);
  for (const auto& [config, frac] :
       std::vector<std::pair<std::string, double>>{{"standard", 0.0}, {"half", 0.5}, {"hub", 1.0}}) {
    const Aircraft b = with_tailplane(a, config, "tailplane");
    ASSERT_EQ(b.surfaces.size(), a.surfaces.size()) << config;
    const double dz = frac * (z_hub - z_tail);
    EXPECT_NEAR(panel(b, "tailplane right")->tip_m.z(), z_tail + dz, 1e-12) << config;
    EXPECT_NEAR(panel(b, "tailplane fin left")->tip_m.z(), z_fin + dz, 1e-12) << config;
    EXPECT_NEAR(panel(b, "tailplane left")->root_m.x(), panel(a, "tailplane left")->root_m.x(),
                0.0);  // x stays
  }
  const Aircraft none = with_tailplane(a, "none", "tailplane");
  EXPECT_EQ(panel(none, "tailplane left"), nullptr);
  EXPECT_EQ(panel(none, "tailplane fin right"), nullptr);
  EXPECT_NE(config_error([&] { (void)with_tailplane(a, "standard", "stabiliser"); }).find("stabiliser"),
            std::string::npos);
  // the study's defaults: the seed's airspeeds and configurations
  ASSERT_EQ(spec.airspeeds_m_s.size(), 4u);
  EXPECT_NEAR(spec.airspeeds_m_s[0], 40 * 0.44704, 1e-9);
  EXPECT_EQ(spec.configurations, (std::vector<std::string>{"standard", "half", "hub", "none"}));
}

// Bad study input stops before anything runs, naming the key.
TEST(TailplaneStudy, BadInputNamesTheKey) {
  const auto error_with = [](const std::string& assignment) {
    toml::table t = load_toml(kStudy);
    apply_override(t, assignment);
    return config_error([&] { (void)read_tailplane_study(t, kStudy); });
  };
  EXPECT_NE(error_with("study.configurations=[\"standard\", \"top\"]").find("study.configurations"),
            std::string::npos);
  EXPECT_NE(error_with("study.airspeeds_mph=[]").find("airspeeds_mph"), std::string::npos);
  EXPECT_NE(error_with("study.airspeeds_mph=[5]").find("airspeeds_mph"), std::string::npos);
  EXPECT_NE(error_with("profile.to_rp=-2").find("to_rp"), std::string::npos);
  EXPECT_NE(error_with("trim.unknown_key=1").find("unknown_key"), std::string::npos);
  EXPECT_NE(error_with("aircraft=\"nowhere.toml\"").find("aircraft"), std::string::npos);
  EXPECT_NE(error_with("study.tail_prefix=\"canard\"").find("canard"), std::string::npos);
}

// The figures are written from the cases (two configurations, two airspeeds): three PNG files.
TEST(TailplaneStudy, FiguresAreWritten) {
  std::vector<TailplaneCase> cases;
  for (const char* config : {"standard", "none"})
    for (double mph : {40.0, 60.0}) {
      TailplaneCase c;
      c.configuration = config, c.airspeed_mph = mph;
      c.modes = {dynamics::mode_of({-0.05, 0.4}), dynamics::mode_of({-1.0, 2.0}),
                 dynamics::mode_of({-0.4, 0.0})};
      c.modes[0].name = "phugoid", c.modes[1].name = "short period", c.modes[2].name = "rotor speed";
      c.derivatives.m_w = -0.1 * mph / 60, c.derivatives.m_q = -1.0;
      c.profile = {{-1, 0, 1, 2}, {-2, 0, 3, 1}, {0.8, 1.0, 1.4, 1.1}};
      cases.push_back(c);
    }
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("gyrosim_tpfig_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto files = write_tailplane_figures(cases, dir);
  ASSERT_EQ(files.size(), 3u);
  for (const auto& f : files) {
    std::ifstream in(dir / f.get<std::string>(), std::ios::binary);
    char sig[8] = {};
    in.read(sig, 8);
    EXPECT_EQ(std::string(sig + 1, 3), "PNG") << f;
  }
  std::filesystem::remove_all(dir);
}
