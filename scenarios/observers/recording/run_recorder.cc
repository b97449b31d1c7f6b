#include "scenarios/observers/recording/run_recorder.h"

#include <cmath>

namespace forcesim::scenarios::recording {
namespace {

void AddXyz(std::vector<std::string>& columns, const std::string& prefix, const std::string& unit_and_frame) {
  for (const char* axis : {"x", "y", "z"}) columns.push_back(prefix + "." + axis + " " + unit_and_frame);
}

void AddWrenchColumns(std::vector<std::string>& columns, const std::string& prefix, const std::string& frame) {
  AddXyz(columns, prefix + ".force", "[N] {" + frame + "}");
  AddXyz(columns, prefix + ".torque", "[N m] {" + frame + "}");
}

}  // namespace

std::vector<std::string> SensorColumns(const sim::RobotLayout& layout, const std::vector<std::string>& motors) {
  std::vector<std::string> c{"time [s]"};
  for (const auto& ft : layout.ft) AddWrenchColumns(c, "ft." + ft.name, ft.name + " sensor frame");
  AddXyz(c, "imu.angular_velocity", "[rad/s] {" + layout.imu.site_name + "}");
  AddXyz(c, "imu.linear_acceleration", "[m/s^2] {" + layout.imu.site_name + "}");
  AddXyz(c, "imu.angular_acceleration", "[rad/s^2] {" + layout.imu.site_name + "}");
  for (const auto& j : layout.joint_names) c.push_back("q." + j + " [rad]");
  for (const auto& m : motors) c.push_back("motor." + m + ".position [rad] {motor shaft; hall encoder}");
  for (const auto& m : motors) c.push_back("motor." + m + ".current [A]");
  return c;
}

std::vector<std::string> MotorTruthColumns(const std::vector<std::string>& motors) {
  std::vector<std::string> c{"time [s]"};
  const std::pair<const char*, const char*> quantities[] = {{"shaft_angle", "[rad] {motor shaft}"},
                                                            {"shaft_speed", "[rad/s] {motor shaft}"},
                                                            {"duty", "[duty]"},
                                                            {"voltage", "[V]"},
                                                            {"back_emf_voltage", "[V]"},
                                                            {"current", "[A]"},
                                                            {"mean_current", "[A] {over the step}"},
                                                            {"shaft_torque", "[N m] {motor shaft}"},
                                                            {"electrical_power", "[W]"},
                                                            {"mechanical_power", "[W]"}};
  for (const auto& [quantity, unit] : quantities)
    for (const auto& m : motors) c.push_back("motor." + m + "." + quantity + " " + unit);
  return c;
}

std::vector<std::string> TruthColumns(const sim::RobotLayout& layout) {
  std::vector<std::string> t{"time [s]"};
  for (const char* q : {"q", "dq", "ddq"})
    for (const auto& j : layout.joint_names)
      t.push_back(std::string(q) + "." + j + (q[0] == 'q' ? " [rad]" : q[1] == 'q' ? " [rad/s]" : " [rad/s^2]"));
  for (const auto& j : layout.joint_names) t.push_back("tau." + j + " [N m]");
  for (const auto& ft : layout.ft) AddWrenchColumns(t, "ft." + ft.name, ft.name + " sensor frame");
  AddXyz(t, "base.position", "[m] {world}");
  for (const char* c : {"w", "x", "y", "z"}) t.push_back(std::string("base.orientation.") + c + " {world}");
  AddXyz(t, "base.linear_velocity", "[m/s] {world}");
  AddXyz(t, "base.angular_velocity", "[rad/s] {world}");
  AddXyz(t, "imu.angular_velocity", "[rad/s] {" + layout.imu.site_name + "}");
  AddXyz(t, "imu.linear_acceleration", "[m/s^2] {" + layout.imu.site_name + "}");
  AddXyz(t, "imu.angular_acceleration", "[rad/s^2] {" + layout.imu.site_name + "}");
  return t;
}

RunRecorder::RunRecorder(RunLog& log, const sim::RobotLayout& layout, const std::vector<std::string>& motors)
    : layout_(layout) {
  sensors_ = log.Table("sensors", SensorColumns(layout, motors));
  if (!motors.empty()) motors_ = log.Table("truth_motors", MotorTruthColumns(motors));
  skin_ = log.Table("skin", std::vector<std::string>{"time [s]", "link", "centroid.x [m] {link}",
                                                     "centroid.y [m] {link}", "centroid.z [m] {link}", "points"});

  truth_ = log.Table("truth", TruthColumns(layout));

  std::vector<std::string> c{"time [s]", "link", "other"};
  AddXyz(c, "position", "[m] {world}");
  AddXyz(c, "normal", "{world}");
  AddXyz(c, "force_on_link", "[N] {world}");
  contacts_ = log.Table("truth_contacts", c);

  std::vector<std::string> e{"time [s]", "link"};
  AddXyz(e, "point", "[m] {world}");
  AddXyz(e, "point_in_link", "[m] {link}");
  AddWrenchColumns(e, "wrench_on_link_at_point", "world");
  e.push_back("points");
  external_ = log.Table("truth_external_wrenches", e);

  std::vector<std::string> w{"time [s]"};
  for (const auto& j : layout.joint_names) AddWrenchColumns(w, "parent_on_child." + j, j + " child link frame");
  joint_wrenches_ = log.Table("truth_joint_wrenches", w);
}

void RunRecorder::Record(const sensors::SensorFrame& s, const sim::TruthFrame& t) {
  sensors_->Add(s.time);
  for (const auto& w : s.ft) sensors_->Add(w.force).Add(w.torque);
  sensors_->Add(s.imu.angular_velocity).Add(s.imu.linear_acceleration).Add(s.imu.angular_acceleration);
  for (Eigen::Index k = 0; k < s.joint_positions.size(); ++k) sensors_->Add(s.joint_positions(k));
  for (Eigen::Index k = 0; k < s.motor_positions.size(); ++k) sensors_->Add(s.motor_positions(k));
  for (Eigen::Index k = 0; k < s.motor_currents.size(); ++k) sensors_->Add(s.motor_currents(k));
  sensors_->EndRow();

  if (motors_) {
    const sim::MotorTruth& m = t.motors;
    motors_->Add(t.time);
    for (const Eigen::VectorXd* v :
         {&m.shaft_angle, &m.shaft_speed, &m.duty, &m.voltage, &m.back_emf_voltage, &m.current, &m.mean_current,
          &m.shaft_torque, &m.electrical_power, &m.mechanical_power})
      for (Eigen::Index k = 0; k < v->size(); ++k) motors_->Add((*v)(k));
    motors_->EndRow();
  }

  for (const auto& c : s.skin) {
    skin_->Add(s.time).Add(layout_.link_names[c.link]).Add(c.centroid_in_link).Add(static_cast<double>(c.num_points));
    skin_->EndRow();
  }

  truth_->Add(t.time);
  for (const Eigen::VectorXd* v : {&t.q, &t.dq, &t.ddq, &t.joint_torque})
    for (Eigen::Index k = 0; k < v->size(); ++k) truth_->Add((*v)(k));
  for (const auto& w : t.ft) truth_->Add(w.force).Add(w.torque);
  truth_->Add(t.base_position_world);
  truth_->Add(t.base_orientation_world.w()).Add(t.base_orientation_world.x());
  truth_->Add(t.base_orientation_world.y()).Add(t.base_orientation_world.z());
  truth_->Add(t.base_linear_velocity_world).Add(t.base_angular_velocity_world);
  truth_->Add(t.imu.angular_velocity).Add(t.imu.linear_acceleration).Add(t.imu.angular_acceleration);
  truth_->EndRow();

  for (const auto& c : t.contacts) {
    contacts_->Add(t.time)
        .Add(layout_.link_names[c.link])
        .Add(c.other_link >= 0 ? layout_.link_names[c.other_link] : "environment");
    contacts_->Add(c.position_world).Add(c.normal_world).Add(c.force_on_link_world);
    contacts_->EndRow();
  }
  for (int link = 0; link < layout_.num_links(); ++link) {
    const auto& e = t.external[link];
    if (!e.active) continue;
    external_->Add(t.time).Add(layout_.link_names[link]).Add(e.point_world).Add(e.point_in_link);
    external_->Add(e.wrench_at_point_in_world.force).Add(e.wrench_at_point_in_world.torque);
    external_->Add(static_cast<double>(e.num_points));
    external_->EndRow();
  }

  joint_wrenches_->Add(t.time);
  for (const auto& w : t.joint_wrench_parent_on_child_at_joint_in_child) joint_wrenches_->Add(w.force).Add(w.torque);
  joint_wrenches_->EndRow();
}

void RunRecorder::Close() {
  for (auto* w : {&sensors_, &skin_, &truth_, &contacts_, &external_, &joint_wrenches_, &motors_})
    if (*w) (*w)->Close();
}

void EstimateRecorder::Close() {
  for (auto* w : {&csv_, &joint_wrenches_, &contact_forces_}) (*w)->Close();
}

std::vector<std::string> EstimateColumns(const estimator::EogModel& model) {
  std::vector<std::string> c{"time [s]"};
  for (const auto& j : model.joint_names()) c.push_back("dq_hat." + j + " [rad/s]");
  for (const auto& j : model.joint_names()) c.push_back("ddq_hat." + j + " [rad/s^2]");
  // in the frame sensors.csv names the IMU's (the URDF link and the MJCF site share the name)
  AddXyz(c, "imu.angular_acceleration_hat",
         "[rad/s^2] {" + (model.imu_frame().empty() ? std::string("IMU frame") : model.imu_frame()) + "}");
  for (const auto& j : model.joint_names()) c.push_back("tau_hat." + j + " [N m]");
  for (const auto& g : model.subgraphs()) {
    const std::string prefix = "external_hat." + g.default_link;
    c.push_back(prefix + ".link");
    c.push_back(prefix + ".contacts");
    c.push_back(prefix + ".rank");
    c.push_back(prefix + ".determined");
    c.push_back(prefix + ".residual [N]");
    AddXyz(c, prefix + ".point", "[m] {link}");
    AddWrenchColumns(c, prefix + ".wrench_on_link_at_point", "link");
  }
  for (const auto& s : model.ft_sensors()) AddWrenchColumns(c, "ft_predicted." + s.name, s.name + " sensor frame");
  return c;
}

EstimateRecorder::EstimateRecorder(RunLog& log, const estimator::EogModel& model) : model_(model) {
  csv_ = log.Table("estimates", EstimateColumns(model));
  std::vector<std::string> w{"time [s]"};
  for (const auto& j : model.joint_names()) AddWrenchColumns(w, "parent_on_child_hat." + j, j + " child link frame");
  joint_wrenches_ = log.Table("estimates_joint_wrenches", w);
  std::vector<std::string> f{"time [s]", "subgraph", "link"};
  AddXyz(f, "point", "[m] {link}");
  AddXyz(f, "force_on_link", "[N] {link}");
  contact_forces_ = log.Table("estimates_contact_forces", f);
}

std::vector<std::string> GradingColumns(const estimator::EogModel& model) {
  std::vector<std::string> c{"time [s]"};
  for (const auto& g : model.subgraphs()) {
    const std::string prefix = "external_true." + g.default_link;
    c.push_back(prefix + ".defined");
    AddWrenchColumns(c, prefix + ".wrench_on_link_at_point", "link of the estimate");
  }
  return c;
}

GradingRecorder::GradingRecorder(RunLog& log, const estimator::EogModel& model) {
  csv_ = log.Table("grading", GradingColumns(model));
}

void GradingRecorder::Record(double time, const std::vector<bool>& valid, const std::vector<spatial::Wrench>& truth) {
  csv_->Add(time);
  for (size_t g = 0; g < valid.size(); ++g) {
    csv_->Add(valid[g] ? 1.0 : 0.0);
    if (valid[g]) {
      csv_->Add(truth[g].force).Add(truth[g].torque);
    } else {
      for (int k = 0; k < 6; ++k) csv_->Add(std::nan(""));
    }
  }
  csv_->EndRow();
}

void EstimateRecorder::Record(double time, const estimator::EogMeasurements& in, const estimator::EogData& e) {
  csv_->Add(time);
  for (int j = 0; j < model_.num_joints(); ++j) csv_->Add(in.dq(j));
  for (int j = 0; j < model_.num_joints(); ++j) csv_->Add(in.ddq(j));
  csv_->Add(in.imu_angular_acceleration);
  for (int j = 0; j < model_.num_joints(); ++j) csv_->Add(e.joint_torques(j));
  for (const auto& g : e.subgraphs) {
    csv_->Add(model_.link_names()[g.link]).Add(static_cast<double>(g.num_contacts));
    csv_->Add(static_cast<double>(g.rank)).Add(g.determined ? 1.0 : 0.0).Add(g.residual_norm).Add(g.point_in_link);
    csv_->Add(g.wrench_at_point_in_link.force).Add(g.wrench_at_point_in_link.torque);
  }
  for (size_t k = 0; k < e.subgraphs.size(); ++k)
    for (const estimator::ContactForceEstimate& f : e.subgraphs[k].forces) {
      contact_forces_->Add(time).Add(model_.subgraphs()[k].default_link).Add(model_.link_names()[f.link]);
      contact_forces_->Add(f.point_in_link).Add(f.force_in_link).EndRow();
    }
  for (const auto& w : e.predicted_ft) csv_->Add(w.force).Add(w.torque);
  csv_->EndRow();
  joint_wrenches_->Add(time);
  for (int j = 0; j < model_.num_joints(); ++j) {
    const spatial::Wrench& w = e.edge_wrench_parent_on_child[model_.joint_edges()[j]];
    joint_wrenches_->Add(w.force).Add(w.torque);
  }
  joint_wrenches_->EndRow();
}

}  // namespace forcesim::scenarios::recording