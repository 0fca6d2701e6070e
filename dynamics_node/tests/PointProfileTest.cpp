// Point-file profiles: natural cubic spline through measured points.
#include "dynamics_node/core/profiles/PointProfile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "dynamics_node/core/profiles/S1002Wheel.hpp"

namespace railcosim::dynamics::profiles {

namespace {
std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

// A spline through S1002 sampled every 0.5 mm on the tread (section B) reproduces the analytic
// curve: interpolation error of a cubic spline is O(h⁴ f''''), far below 1e-4 mm here.
TEST(PointProfileTest, ReproducesSampledS1002Tread) {
  const S1002Wheel w;
  std::string text = "# S1002 tread sample\n";
  for (double s = -25.0; s <= 32.0 + 1e-9; s += 0.5) {
    text += std::to_string(s) + ", " + std::to_string(w.evaluate(s).z_mm) + "\n";
  }
  const auto p = PointProfile::fromFile(writeTemp("tread.txt", text));
  for (double s = -20.0; s <= 28.0; s += 0.37) {
    EXPECT_NEAR(p.evaluate(s).z_mm, w.evaluate(s).z_mm, 2e-5) << "s = " << s;
    EXPECT_NEAR(p.evaluate(s).dz, w.evaluate(s).dz, 2e-5) << "s = " << s;
    EXPECT_NEAR(p.evaluate(s).d2z_mm, w.evaluate(s).d2z_mm, 2e-4) << "s = " << s;
  }
}

TEST(PointProfileTest, RejectsBadFilesWithLineNumbers) {
  try {
    PointProfile::fromFile(writeTemp("bad1.txt", "0 0\n1 1\nfoo bar\n"));
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  try {
    PointProfile::fromFile(writeTemp("bad2.txt", "0 0\n2 1\n1 1\n3 3\n"));
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("strictly increasing"), std::string::npos) << e.what();
  }
  EXPECT_THROW(PointProfile::fromFile(writeTemp("bad3.txt", "0 0\n1 1\n")), std::invalid_argument);
  EXPECT_THROW(PointProfile::fromFile(writeTemp("bad4.txt", "0 0 0\n1 1 1\n2 2 2\n3 3 3\n")),
               std::invalid_argument);
  EXPECT_THROW(PointProfile::fromFile("/nonexistent/profile.txt"), std::invalid_argument);
}

}  // namespace railcosim::dynamics::profiles
