// The channels of run.mat from the CSV headers: the expectations are written out by hand from
// the lab's layout (YarpRobotLoggerDevice's names) and scenarios/OUTPUTS.md's rules.
#include "scenarios/observers/recording/mat_channels.h"

#include <gtest/gtest.h>

namespace forcesim::scenarios::recording {
namespace {

using Path = std::vector<std::string>;

std::vector<bool> NoLabels(const std::vector<std::string>& columns) { return std::vector<bool>(columns.size()); }

TEST(MatChannels, AHeaderGivesNameUnitAndFrame) {
  const ColumnHeader h = ParseColumnHeader("ft.l_arm_ft.torque.z [N m] {l_arm_ft sensor frame}");
  EXPECT_EQ(h.parts, (Path{"ft", "l_arm_ft", "torque", "z"}));
  EXPECT_EQ(h.unit, "N m");
  EXPECT_EQ(h.frame, "l_arm_ft sensor frame");
  const ColumnHeader bare = ParseColumnHeader("points");
  EXPECT_EQ(bare.parts, (Path{"points"}));
  EXPECT_EQ(bare.unit, "");
  EXPECT_EQ(bare.frame, "");
}

TEST(MatChannels, JointsAndComponentsBecomeTheElementsOfOneChannel) {
  const std::vector<std::string> columns = {"time [s]",
                                            "q.l_knee [rad]",
                                            "q.r_knee [rad]",
                                            "q.neck_yaw [rad]",
                                            "base.position.x [m] {world}",
                                            "base.position.y [m] {world}",
                                            "base.position.z [m] {world}",
                                            "motor.m0.current [A]",
                                            "motor.m1.current [A]"};
  const auto c = PlanChannels(columns, NoLabels(columns));
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].path, (Path{"q"}));
  EXPECT_EQ(c[0].elements, (Path{"l_knee", "r_knee", "neck_yaw"}));
  EXPECT_EQ(c[0].units, (Path{"rad", "rad", "rad"}));
  EXPECT_EQ(c[0].first_column, 1);
  EXPECT_EQ(c[0].count, 3);
  EXPECT_EQ(c[1].path, (Path{"base", "position"}));
  EXPECT_EQ(c[1].elements, (Path{"x", "y", "z"}));
  EXPECT_EQ(c[1].frame, "world");
  EXPECT_EQ(c[2].path, (Path{"motor", "current"}));  // the motor is the element, in the middle
  EXPECT_EQ(c[2].elements, (Path{"m0", "m1"}));
  EXPECT_EQ(c[2].first_column, 7);
}

TEST(MatChannels, OtherUnitsFramesOrQuantitiesAreOtherChannels) {
  const std::vector<std::string> columns = {"time [s]",
                                            "ft.a.force.x [N] {a}",
                                            "ft.a.force.y [N] {a}",
                                            "ft.a.force.z [N] {a}",
                                            "ft.a.torque.x [N m] {a}",
                                            "ft.b.force.x [N] {b}",
                                            "q_ref.j [rad]",
                                            "q_encoder.j [rad]"};
  const auto c = PlanChannels(columns, NoLabels(columns));
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0].path, (Path{"ft", "a", "force"}));
  EXPECT_EQ(c[0].count, 3);
  EXPECT_EQ(c[1].path, (Path{"ft", "a", "torque", "x"}));  // alone: a channel of its whole name
  EXPECT_EQ(c[1].elements, (Path{"x"}));
  EXPECT_EQ(c[2].path, (Path{"ft", "b", "force", "x"}));
  // the first part varying is another quantity, not an element of one
  EXPECT_EQ(c[3].path, (Path{"q_ref", "j"}));
  EXPECT_EQ(c[4].path, (Path{"q_encoder", "j"}));
}

TEST(MatChannels, ANameThatIsAlsoAStructOfOtherColumnsStaysApart) {
  // external_hat.s.{contacts,rank} would be a channel named external_hat.s, which is also the
  // struct of external_hat.s.point.*: each is a channel of its own
  const std::vector<std::string> columns = {"time [s]", "external_hat.s.contacts", "external_hat.s.rank",
                                            "external_hat.s.point.x [m] {link}", "external_hat.s.point.y [m] {link}"};
  const auto c = PlanChannels(columns, NoLabels(columns));
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].path, (Path{"external_hat", "s", "contacts"}));
  EXPECT_EQ(c[1].path, (Path{"external_hat", "s", "rank"}));
  EXPECT_EQ(c[2].path, (Path{"external_hat", "s", "point"}));
  EXPECT_EQ(c[2].elements, (Path{"x", "y"}));
}

TEST(MatChannels, LabelColumnsAreChannelsOfTheirOwn) {
  const std::vector<std::string> columns = {"time [s]", "link", "other", "position.x [m] {world}"};
  const auto c = PlanChannels(columns, {false, true, true, false});
  ASSERT_EQ(c.size(), 3u);
  EXPECT_TRUE(c[0].labels);
  EXPECT_EQ(c[0].path, (Path{"link"}));
  EXPECT_TRUE(c[1].labels);
  EXPECT_EQ(c[1].path, (Path{"other"}));
  EXPECT_FALSE(c[2].labels);
  EXPECT_EQ(c[2].path, (Path{"position", "x"}));
}

TEST(MatChannels, SensorsTakeTheLabsNames) {
  std::vector<std::string> columns = {"time [s]"};
  for (const char* q : {"force", "torque"})
    for (const char* a : {"x", "y", "z"})
      columns.push_back(std::string("ft.l_arm_ft.") + q + "." + a + (q[0] == 'f' ? " [N]" : " [N m]") +
                        " {l_arm_ft sensor frame}");
  for (const char* a : {"x", "y", "z"}) columns.push_back(std::string("imu.angular_velocity.") + a + " [rad/s] {imu}");
  for (const char* a : {"x", "y", "z"})
    columns.push_back(std::string("imu.linear_acceleration.") + a + " [m/s^2] {imu}");
  columns.insert(columns.end(),
                 {"q.l_knee [rad]", "q.r_knee [rad]", "motor.m0.position [rad] {motor shaft}",
                  "motor.m1.position [rad] {motor shaft}", "motor.m0.current [A]", "motor.m1.current [A]"});
  const auto c = PlanSensorChannels(columns, NoLabels(columns));
  ASSERT_EQ(c.size(), 6u);
  EXPECT_EQ(c[0].path, (Path{"FTs", "l_arm_ft"}));
  EXPECT_EQ(c[0].elements, (Path{"f_x", "f_y", "f_z", "mu_x", "mu_y", "mu_z"}));
  EXPECT_EQ(c[0].units, (Path{"N", "N", "N", "N m", "N m", "N m"}));
  EXPECT_EQ(c[0].count, 6);
  EXPECT_EQ(c[1].path, (Path{"gyros", "imu"}));
  EXPECT_EQ(c[1].elements, (Path{"omega_x", "omega_y", "omega_z"}));
  EXPECT_EQ(c[2].path, (Path{"accelerometers", "imu"}));
  EXPECT_EQ(c[2].elements, (Path{"a_x", "a_y", "a_z"}));
  EXPECT_EQ(c[3].path, (Path{"joints_state", "positions"}));
  EXPECT_EQ(c[3].elements, (Path{"l_knee", "r_knee"}));
  EXPECT_EQ(c[3].first_column, 13);
  EXPECT_EQ(c[4].path, (Path{"motors_state", "positions"}));
  EXPECT_EQ(c[5].path, (Path{"motors_state", "currents"}));
  EXPECT_EQ(c[5].elements, (Path{"m0", "m1"}));
}

TEST(MatChannels, FieldNamesAreMatlabIdentifiers) {
  EXPECT_EQ(MatFieldName("l_hip_pitch"), "l_hip_pitch");
  EXPECT_EQ(MatFieldName("0th-joint"), "x0th_joint");
  EXPECT_EQ(MatFieldName(std::string(80, 'a')).size(), 63u);
  EXPECT_THROW(PlanChannels({"t [s]", "q.a"}, {false, false}), std::logic_error);
}

}  // namespace
}  // namespace forcesim::scenarios::recording
