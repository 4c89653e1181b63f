// tests/scenarios/cli_test.cpp ↔ scenarios/main.cpp: the command line end to end.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fs = std::filesystem;

namespace {
const std::string kData = std::string(GYRO_SOURCE_DIR) + "/tests/scenarios/data/";

struct Result {
  int code;
  std::string err;
};
Result gyrosim(const std::string& args) {
  const fs::path log = fs::temp_directory_path() / ("gyrosim_cli_" + std::to_string(::getpid()) + ".log");
  const std::string cmd = std::string(GYROSIM_EXE) + " " + args + " 2> " + log.string() + " > /dev/null";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gyrosim_cli_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}
}  // namespace

TEST(Cli, RunWritesResultAndResolvedScenario) {
  const fs::path out = fresh_dir("ok");
  const auto r = gyrosim("run " + kData + "tiny_couette.toml --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out / "result.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["case"], "couette");
  EXPECT_TRUE(j["passed"].get<bool>());
  EXPECT_TRUE(fs::exists(out / "scenario.resolved.toml"));
  // the defaults that were used are written out
  std::ifstream res(out / "scenario.resolved.toml");
  std::stringstream ss;
  ss << res.rdbuf();
  EXPECT_NE(ss.str().find("u_wall"), std::string::npos);
  // a finished result is not overwritten without being asked
  const auto again = gyrosim("run " + kData + "tiny_couette.toml --out " + out.string());
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("--overwrite"), std::string::npos) << again.err;
  EXPECT_EQ(gyrosim("run " + kData + "tiny_couette.toml --overwrite --out " + out.string()).code, 0);
  fs::remove_all(out);
}

TEST(Cli, BadInputNamesFileKeyAndRangeAndLeavesNoResult) {
  const fs::path out = fresh_dir("bad");
  auto r = gyrosim("run " + kData + "negative_width.toml --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("negative_width.toml:4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("params.width"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("4 … 4096"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "result.json"));
  r = gyrosim("run " + kData + "unknown_key.toml --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("widht"), std::string::npos) << r.err;
  // a time step that makes the inflow faster than the lattice speed limit: the message says which
  // speed, which dx and dt, and what dt would do
  r = gyrosim(
      "run " + std::string(GYRO_SOURCE_DIR) +
      "/scenarios/validation/cylinder.toml --set params.diameter_cells=20 --set params.dt_s=0.01 --out " +
      out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("cylinder.toml: key 'params.dt_s' = 0.01"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("peak inflow speed U_max 0.3 m/s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("dx = 0.005 m and dt = 0.01 s"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "result.json"));
  r = gyrosim("run " + kData + "tiny_couette.toml --set params.tau=0.4 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("params.tau"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "result.json"));
  fs::remove_all(out);
}
