#include "estimator/robot_description.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace forcesim::estimator {
namespace {

// Collects urdfdom's console messages so that a parse failure can be reported in one
// message instead of being printed on stderr.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages_.empty()) messages_ += "; ";
      messages_ += text;
    }
  }
  const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

[[noreturn]] void Fail(const std::string& file, const std::string& element, const std::string& what) {
  throw DescriptionError(file + ": " + element + ": " + what);
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << pose.position.x, pose.position.y, pose.position.z;
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

GeometryDescription ToGeometry(const std::string& file, const std::string& element, const urdf::Pose& origin,
                               const urdf::GeometrySharedPtr& geometry) {
  GeometryDescription g;
  g.X_link_geometry = ToIsometry(origin);
  if (!geometry) Fail(file, element, "expected a <geometry> child");
  switch (geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*geometry);
      g.shape = GeometryDescription::Shape::kBox;
      g.box_size << box.dim.x, box.dim.y, box.dim.z;
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(*geometry);
      g.shape = GeometryDescription::Shape::kCylinder;
      g.radius = cylinder.radius;
      g.length = cylinder.length;
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(*geometry);
      g.shape = GeometryDescription::Shape::kSphere;
      g.radius = sphere.radius;
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(*geometry);
      g.shape = GeometryDescription::Shape::kMesh;
      g.mesh_filename = mesh.filename;
      break;
    }
    default:
      Fail(file, element, "unsupported geometry: expected box, cylinder, sphere or mesh");
  }
  return g;
}

void CheckMassProperties(const std::string& file, const LinkDescription& link, MassPropertyCheck check) {
  const std::string element = "link '" + link.name + "' <inertial>";
  if (!std::isfinite(link.mass) || link.mass < 0) Fail(file, element, "expected a finite mass >= 0");
  const Eigen::Matrix3d& I = link.inertia_about_com_in_link;
  if (!I.allFinite() || !link.com_in_link.allFinite())
    Fail(file, element, "expected finite centre of mass and inertia");
  if (check == MassPropertyCheck::kEquations) {
    const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    if (moments.minCoeff() < -1e-12 * std::max(1.0, moments.cwiseAbs().maxCoeff()))
      Fail(file, element, "expected a positive semi-definite inertia (a principal moment is negative)");
    return;
  }
  if (link.mass == 0) {
    if (I.norm() > 0) Fail(file, element, "a zero mass with a non-zero inertia is not physical; expected both zero");
    return;
  }
  const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  const double tolerance = 1e-12 * std::max(1e-12, moments.cwiseAbs().maxCoeff());
  if (moments.minCoeff() <= 0)
    Fail(file, element, "expected a positive-definite inertia for a link with mass (principal moments must be > 0)");
  if (moments(0) + moments(1) < moments(2) - tolerance)
    Fail(file, element, "inertia breaks the triangle inequality (A + B >= C of the principal moments)");
}

std::string ChildText(const tinyxml2::XMLElement* element, const char* child) {
  const tinyxml2::XMLElement* c = element->FirstChildElement(child);
  if (!c || !c->GetText()) return "";
  std::string text = c->GetText();
  const auto begin = text.find_first_not_of(" \t\r\n");
  const auto end = text.find_last_not_of(" \t\r\n");
  return begin == std::string::npos ? "" : text.substr(begin, end - begin + 1);
}

Eigen::Vector3d ParseTriple(const std::string& file, const std::string& element, const char* text) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (!text) return v;
  std::istringstream in(text);
  if (!(in >> v(0) >> v(1) >> v(2))) Fail(file, element, "expected three numbers");
  return v;
}

// urdfdom 3.0.1 passes some attribute values to printf as the format of its error messages when
// they fail to parse (urdf_parser/src/pose.cpp:102,114: <origin xyz rpy>; link.cpp:93,126,150,
// 173,182,299: <material name>, <color rgba>, <sphere radius>, <box size>, <cylinder length
// radius>, <mass value>): a '%' there makes it read arguments that do not exist (a crash, or a
// gigabyte of output for "%.900000000e"). Those values are numbers, or a material's name, so a '%'
// is never valid: the file is refused before urdfdom reads it.
void RejectPrintfDirectivesUrdfdomWouldFormat(const std::string& file, const std::string& text) {
  // urdfdom parses with TinyXML 1 (urdf_parser/src/model.cpp: TiXmlDocument::Parse of the text's
  // c_str()), whose tree can differ from tinyxml2's: outside its UTF-8 mode (a file without an
  // XML declaration, or declaring another encoding) it keeps only the low byte of a character
  // reference, so "&#4294967333;" or "&#x125;" is a '%' to it. So the guard reads the same tree.
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error())
    Fail(file, "<robot>",
         "not a valid URDF (XML error at line " + std::to_string(doc.ErrorRow()) + ": " + doc.ErrorDesc() + ")");
  static const char* const kFormatted[] = {"origin", "material", "color", "sphere", "box", "cylinder", "mass"};
  std::vector<const TiXmlElement*> stack;
  for (const TiXmlElement* e = doc.FirstChildElement(); e; e = e->NextSiblingElement()) stack.push_back(e);
  while (!stack.empty()) {
    const TiXmlElement* e = stack.back();
    stack.pop_back();
    const std::string name = e->Value();
    if (std::find(std::begin(kFormatted), std::end(kFormatted), name) != std::end(kFormatted)) {
      for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
        if (!std::strchr(a->Value(), '%')) continue;
        Fail(file, "<" + name + "> (line " + std::to_string(e->Row()) + ") attribute '" + a->Name() + "'",
             std::string("expected ") + (name == "material" ? "a name" : "numbers") + " without '%', got '" +
                 a->Value() + "'");
      }
    }
    for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) stack.push_back(c);
  }
}

// The whole file, read once: the XML parsers and urdfdom all see these bytes. A URDF is text of
// some kilobytes (iCub's: 30 KB); a device, a directory or a file over 64 MB is refused.
std::string ReadUrdfText(const std::string& file) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(file, error);
  if (error || !fs::exists(status)) Fail(file, "file", "cannot be opened; expected a readable URDF file");
  if (!fs::is_regular_file(status)) Fail(file, "file", "is not a regular file; expected a URDF file");
  constexpr std::uintmax_t kMaxBytes = 64u << 20;
  const std::uintmax_t size = fs::file_size(file, error);
  if (error) Fail(file, "file", "cannot be read (" + error.message() + "); expected a readable URDF file");
  if (size > kMaxBytes) Fail(file, "file", "is " + std::to_string(size) + " bytes; expected a URDF of at most 64 MB");
  std::ifstream stream(file, std::ios::binary);
  if (!stream) Fail(file, "file", "cannot be opened; expected a readable URDF file");
  std::string text(static_cast<size_t>(size), '\0');
  stream.read(text.data(), static_cast<std::streamsize>(size));
  if (!stream) Fail(file, "file", "could not be read whole");
  return text;
}

void ParseForceTorqueSensors(const std::string& file, const tinyxml2::XMLDocument& doc, RobotDescription& robot) {
  const tinyxml2::XMLElement* root = doc.FirstChildElement("robot");
  if (!root) Fail(file, "document", "expected a <robot> root element");
  for (const tinyxml2::XMLElement* s = root->FirstChildElement("sensor"); s; s = s->NextSiblingElement("sensor")) {
    const char* type = s->Attribute("type");
    if (!type || std::string(type) != "force_torque") continue;
    ForceTorqueSensorDescription ft;
    ft.name = s->Attribute("name") ? s->Attribute("name") : "";
    const std::string element = "<sensor name=\"" + ft.name + "\" type=\"force_torque\">";
    if (ft.name.empty()) Fail(file, "<sensor type=\"force_torque\">", "expected a name attribute");
    if (robot.FindForceTorqueSensor(ft.name) >= 0) Fail(file, element, "duplicate sensor name");
    const tinyxml2::XMLElement* parent = s->FirstChildElement("parent");
    const char* joint_name = parent ? parent->Attribute("joint") : nullptr;
    if (!joint_name)
      Fail(file, element, "expected <parent joint=\"...\"/> naming the fixed joint that holds the sensor");
    ft.joint = robot.FindJoint(joint_name);
    if (ft.joint < 0) Fail(file, element + " <parent joint>", std::string("unknown joint '") + joint_name + "'");
    if (robot.joints[ft.joint].movable())
      Fail(file, element + " <parent joint>",
           std::string("joint '") + joint_name + "' is movable; expected a fixed joint");
    if (robot.ForceTorqueSensorOnJoint(ft.joint) >= 0)
      Fail(file, element, std::string("joint '") + joint_name + "' already holds another F/T sensor");
    const tinyxml2::XMLElement* body = s->FirstChildElement("force_torque");
    const std::string frame = body ? ChildText(body, "frame") : "";
    const std::string direction = body ? ChildText(body, "measure_direction") : "";
    if (frame == "child") {
      ft.frame = ForceTorqueSensorDescription::Frame::kChild;
    } else if (frame == "parent") {
      ft.frame = ForceTorqueSensorDescription::Frame::kParent;
      ft.X_child_sensor = robot.joints[ft.joint].X_parent_child.inverse();
    } else if (frame == "sensor") {
      ft.frame = ForceTorqueSensorDescription::Frame::kSensor;
      const tinyxml2::XMLElement* origin = s->FirstChildElement("origin");
      if (!origin) Fail(file, element, "frame 'sensor' expects an <origin> (pose of the sensor in the child link)");
      const Eigen::Vector3d xyz = ParseTriple(file, element + " <origin xyz>", origin->Attribute("xyz"));
      const Eigen::Vector3d rpy = ParseTriple(file, element + " <origin rpy>", origin->Attribute("rpy"));
      ft.X_child_sensor.translation() = xyz;
      ft.X_child_sensor.linear() =
          (Eigen::AngleAxisd(rpy(2), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy(1), Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(rpy(0), Eigen::Vector3d::UnitX()))
              .toRotationMatrix();
    } else {
      Fail(file, element + " <frame>", "expected child, parent or sensor, got '" + frame + "'");
    }
    if (!spatial::ParseFtMeasureDirection(direction, ft.direction))
      Fail(file, element + " <measure_direction>",
           "expected child_to_parent or parent_to_child, got '" + direction + "'");
    robot.ft_sensors.push_back(ft);
  }
}

}  // namespace

int RobotDescription::FindLink(const std::string& n) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  return -1;
}

int RobotDescription::FindJoint(const std::string& n) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == n) return static_cast<int>(i);
  return -1;
}

int RobotDescription::FindForceTorqueSensor(const std::string& n) const {
  for (size_t i = 0; i < ft_sensors.size(); ++i)
    if (ft_sensors[i].name == n) return static_cast<int>(i);
  return -1;
}

int RobotDescription::ForceTorqueSensorOnJoint(int joint) const {
  for (size_t i = 0; i < ft_sensors.size(); ++i)
    if (ft_sensors[i].joint == joint) return static_cast<int>(i);
  return -1;
}

std::vector<Eigen::Isometry3d> RobotDescription::ZeroPosePoses() const {
  std::vector<Eigen::Isometry3d> X_root_link(links.size(), Eigen::Isometry3d::Identity());
  std::vector<int> stack{root_link};
  while (!stack.empty()) {
    const int link = stack.back();
    stack.pop_back();
    for (int j : links[link].child_joints) {
      X_root_link[joints[j].child_link] = X_root_link[link] * joints[j].X_parent_child;
      stack.push_back(joints[j].child_link);
    }
  }
  return X_root_link;
}

double RobotDescription::TotalMass() const {
  double total = 0;
  for (const auto& link : links) total += link.mass;
  return total;
}

double RobotDescription::MassBeyond(int joint) const {
  double mass = 0;
  std::vector<int> stack{joints[joint].child_link};
  while (!stack.empty()) {
    const int l = stack.back();
    stack.pop_back();
    mass += links[l].mass;
    for (int j : links[l].child_joints) stack.push_back(joints[j].child_link);
  }
  return mass;
}

namespace {

// urdfdom's model of the text, after tinyxml2 has checked it (tinyxml2 first: it refuses what
// TinyXML 1 would recurse into without bound, elements nested over 100 deep, and files that
// TinyXML 1 accepts with control characters; the F/T sensors are read from its tree).
urdf::ModelInterfaceSharedPtr ParseUrdf(const std::string& file, const std::string& text, tinyxml2::XMLDocument& xml) {
  if (xml.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    Fail(file, "<robot>", std::string("not a valid URDF (XML error: ") + xml.ErrorStr() + ")");
  RejectPrintfDirectivesUrdfdomWouldFormat(file, text);
  CapturingOutputHandler handler;
  console_bridge::useOutputHandler(&handler);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  console_bridge::restorePreviousOutputHandler();
  if (!model) Fail(file, "<robot>", "not a valid URDF (urdfdom: " + handler.messages() + ")");
  return model;
}

// Links, in a depth-first order from the root so that parents precede children.
std::vector<urdf::LinkConstSharedPtr> LinksParentsFirst(const std::string& file, const urdf::ModelInterface& model) {
  const urdf::LinkConstSharedPtr root = model.getRoot();
  if (!root) Fail(file, "<robot>", "expected exactly one root link");
  std::vector<urdf::LinkConstSharedPtr> order{root};
  for (size_t i = 0; i < order.size(); ++i) {
    std::vector<urdf::LinkSharedPtr> children = order[i]->child_links;
    std::sort(children.begin(), children.end(), [](const auto& a, const auto& b) { return a->name < b->name; });
    order.insert(order.begin() + static_cast<long>(i) + 1, children.begin(), children.end());
  }
  if (order.size() != model.links_.size()) Fail(file, "<robot>", "expected one connected tree of links");
  return order;
}

LinkDescription ToLink(const std::string& file, const urdf::Link& urdf_link, MassPropertyCheck check) {
  LinkDescription link;
  link.name = urdf_link.name;
  if (urdf_link.inertial) {
    const urdf::Inertial& in = *urdf_link.inertial;
    const Eigen::Isometry3d X_link_inertial = ToIsometry(in.origin);
    Eigen::Matrix3d I_inertial;
    I_inertial << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    link.mass = in.mass;
    link.com_in_link = X_link_inertial.translation();
    link.inertia_about_com_in_link = X_link_inertial.linear() * I_inertial * X_link_inertial.linear().transpose();
  }
  CheckMassProperties(file, link, check);
  for (const auto& v : urdf_link.visual_array) {
    GeometryDescription g = ToGeometry(file, "link '" + link.name + "' <visual>", v->origin, v->geometry);
    if (v->material) g.rgba << v->material->color.r, v->material->color.g, v->material->color.b, v->material->color.a;
    link.visuals.push_back(g);
  }
  for (const auto& c : urdf_link.collision_array)
    link.collisions.push_back(ToGeometry(file, "link '" + link.name + "' <collision>", c->origin, c->geometry));
  return link;
}

// The joint's axis, damping, friction and limits (movable joints only).
void ReadJointAxisAndLimits(const std::string& file, const std::string& element, const urdf::Joint& uj,
                            JointDescription& joint) {
  joint.axis_in_child << uj.axis.x, uj.axis.y, uj.axis.z;
  if (!joint.axis_in_child.allFinite() || joint.axis_in_child.norm() < 1e-9)
    Fail(file, element + " <axis>", "expected a non-zero axis");
  joint.axis_in_child.normalize();
  if (uj.dynamics) {
    joint.damping = uj.dynamics->damping;
    joint.friction = uj.dynamics->friction;
  }
  if (uj.limits) {
    joint.effort = uj.limits->effort;
    joint.velocity = uj.limits->velocity;
    if (joint.type == JointDescription::Type::kRevolute) {
      joint.has_position_limits = true;
      joint.lower = uj.limits->lower;
      joint.upper = uj.limits->upper;
      if (!(joint.lower <= joint.upper)) Fail(file, element + " <limit>", "expected lower <= upper");
    }
  }
}

JointDescription ToJoint(const std::string& file, const urdf::Joint& uj, const RobotDescription& robot) {
  JointDescription joint;
  joint.name = uj.name;
  const std::string element = "joint '" + joint.name + "'";
  switch (uj.type) {
    case urdf::Joint::REVOLUTE:
      joint.type = JointDescription::Type::kRevolute;
      break;
    case urdf::Joint::CONTINUOUS:
      joint.type = JointDescription::Type::kContinuous;
      break;
    case urdf::Joint::FIXED:
      joint.type = JointDescription::Type::kFixed;
      break;
    default:
      Fail(file, element, "unsupported joint type; expected revolute, continuous or fixed");
  }
  joint.parent_link = robot.FindLink(uj.parent_link_name);
  joint.child_link = robot.FindLink(uj.child_link_name);
  joint.X_parent_child = ToIsometry(uj.parent_to_joint_origin_transform);
  if (joint.movable()) ReadJointAxisAndLimits(file, element, uj, joint);
  return joint;
}

}  // namespace

RobotDescription LoadRobotDescription(const std::string& file, MassPropertyCheck check) {
  const std::string text = ReadUrdfText(file);
  tinyxml2::XMLDocument xml;
  const urdf::ModelInterfaceSharedPtr model = ParseUrdf(file, text, xml);
  RobotDescription robot;
  robot.source_file = file;
  robot.name = model->getName();
  const std::vector<urdf::LinkConstSharedPtr> order = LinksParentsFirst(file, *model);
  for (const auto& urdf_link : order) robot.links.push_back(ToLink(file, *urdf_link, check));
  robot.root_link = 0;
  // Joints, in the order of their child links.
  for (size_t i = 1; i < order.size(); ++i) {
    robot.joints.push_back(ToJoint(file, *order[i]->parent_joint, robot));
    const JointDescription& joint = robot.joints.back();
    robot.links[joint.child_link].parent_joint = static_cast<int>(robot.joints.size()) - 1;
    robot.links[joint.parent_link].child_joints.push_back(static_cast<int>(robot.joints.size()) - 1);
  }
  ParseForceTorqueSensors(file, xml, robot);
  return robot;
}

}  // namespace forcesim::estimator