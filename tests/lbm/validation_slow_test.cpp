// tests/lbm/validation_slow_test.cpp — validation cases too long for every CI run (label: slow).
#include <gtest/gtest.h>

#include "scenarios/params.hpp"
#include "scenarios/validation_cases.hpp"

TEST(ValidationSlow, SphereRe100SchillerNaumann) {
  const std::string file = std::string(GYRO_SOURCE_DIR) + "/scenarios/validation/sphere.toml";
  toml::table t = gyro::scenarios::load_toml(file);
  const auto r = gyro::scenarios::run_validation_case(t, file);
  for (const auto& [name, m] : r["metrics"].items())
    EXPECT_TRUE(m["passed"].get<bool>()) << name << ": " << m.dump();
}

// issue 3: a jet onto the ground, pressure integral against the jet's momentum flux (not yet within
// 3 %: see docs/VALIDATION.md)
TEST(ValidationSlow, GroundStagnationMomentumBalance) {
  const std::string file = std::string(GYRO_SOURCE_DIR) + "/scenarios/validation/ground_stagnation.toml";
  toml::table t = gyro::scenarios::load_toml(file);
  const auto r = gyro::scenarios::run_validation_case(t, file);
  for (const auto& [name, m] : r["metrics"].items())
    EXPECT_TRUE(m["passed"].get<bool>()) << name << ": " << m.dump();
}
