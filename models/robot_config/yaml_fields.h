// Reading YAML maps field by field with the full path of every field in error messages
// ("<file>: controllers[0].gains.kp: expected a number >= 0, got -1"), and rejecting fields that
// were never read (a typo never silently becomes a default). Shared by the scenario and the
// robot configuration loaders.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "models/robot_config/input_error.h"

namespace forcesim {

// A number as the error messages print it.
inline std::string NumberText(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The document of a YAML file; throws InputError naming the file and, for a syntax error, the
// line. `expected` says what the file should be ("a sweep YAML file").
inline YAML::Node LoadYamlFile(const std::string& path, const std::string& expected) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path + ": file: cannot be opened; expected " + expected);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": line " + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  if (!root || root.IsNull()) throw InputError(path + ": document: empty; expected " + expected);
  return root;
}

// A value as an error message quotes it: a scalar's text, else what kind of node it is.
inline std::string DescribeYamlValue(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  return "nothing";
}

// A YAML map whose fields are read with their full path for error messages; fields that
// were never read are typos and are rejected.
class Fields {
 public:
  Fields(const YAML::Node& node, std::string file, std::string path)
      : node_(node), file_(std::move(file)), path_(std::move(path)) {
    if (!node_.IsMap()) Fail("", "expected a map of fields");
    std::set<std::string> seen;
    for (const auto& kv : node_) {
      if (!kv.first.IsScalar()) Fail("", "a field's name is " + DescribeYamlValue(kv.first) + "; expected names");
      if (!seen.insert(kv.first.Scalar()).second) Fail(kv.first.Scalar(), "given twice; expected once");
    }
  }

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    const std::string field = path_.empty() ? key : (key.empty() ? path_ : path_ + "." + key);
    throw InputError(file_ + ": " + (field.empty() ? "document" : field) + ": " + what);
  }
  std::string Path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& file() const { return file_; }

  bool Has(const std::string& key) const { return static_cast<bool>(node_[key]); }
  YAML::Node Node(const std::string& key) {
    used_.insert(key);
    return node_[key];
  }

  double Number(const std::string& key) {
    const YAML::Node n = Required(key);
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) Fail(key, "expected a finite number");
      return v;
    } catch (const YAML::BadConversion&) {
      Fail(key, "expected a number, got " + DescribeYamlValue(n));
    }
  }
  double Number(const std::string& key, double fallback) {
    return Has(key) ? Number(key) : (used_.insert(key), fallback);
  }
  double Positive(const std::string& key, std::optional<double> fallback = std::nullopt) {
    const double v = fallback && !Has(key) ? Number(key, *fallback) : Number(key);
    if (!(v > 0)) Fail(key, "expected a positive number, got " + Text(v));
    return v;
  }
  double NonNegative(const std::string& key, double fallback) {
    const double v = Number(key, fallback);
    if (v < 0) Fail(key, "expected a number >= 0, got " + Text(v));
    return v;
  }
  int Integer(const std::string& key, int fallback) {
    if (!Has(key)) return used_.insert(key), fallback;
    const YAML::Node n = Node(key);
    try {
      return n.as<int>();
    } catch (const YAML::BadConversion&) {
      Fail(key, "expected an integer, got " + DescribeYamlValue(n));
    }
  }
  bool Boolean(const std::string& key, bool fallback) {
    if (!Has(key)) return used_.insert(key), fallback;
    const YAML::Node n = Node(key);
    try {
      return n.as<bool>();
    } catch (const YAML::BadConversion&) {
      Fail(key, "expected true or false, got " + DescribeYamlValue(n));
    }
  }
  std::string String(const std::string& key) {
    const YAML::Node n = Required(key);
    if (!n.IsScalar()) Fail(key, "expected a string");
    return n.as<std::string>();
  }
  std::string String(const std::string& key, const std::string& fallback) {
    return Has(key) ? String(key) : (used_.insert(key), fallback);
  }
  Eigen::Vector3d Vector3(const std::string& key) {
    const YAML::Node n = Required(key);
    if (!n.IsSequence() || n.size() != 3) Fail(key, "expected a list of three numbers [x, y, z]");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      try {
        v(i) = n[i].as<double>();
      } catch (const YAML::BadConversion&) {
        Fail(key, "expected a list of three numbers [x, y, z]");
      }
      if (!std::isfinite(v(i))) Fail(key, "expected finite numbers");
    }
    return v;
  }
  Eigen::Vector3d Vector3(const std::string& key, const Eigen::Vector3d& fallback) {
    return Has(key) ? Vector3(key) : (used_.insert(key), fallback);
  }

  // A list of strings, e.g. [a, b, c].
  std::vector<std::string> StringList(const std::string& key) {
    const YAML::Node n = Required(key);
    if (!n.IsSequence()) Fail(key, "expected a list of names [a, b, ...]");
    std::vector<std::string> out;
    for (size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar()) Fail(key + "[" + std::to_string(i) + "]", "expected a name");
      out.push_back(n[i].as<std::string>());
    }
    return out;
  }

  // `expected` says what the field could have been (default: a spelling hint).
  void RejectUnknown(const std::string& expected = "") const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (!used_.count(key)) Fail(key, "unknown field; " + (expected.empty() ? "check its spelling" : expected));
    }
  }

 private:
  static std::string Text(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  YAML::Node Required(const std::string& key) {
    used_.insert(key);
    const YAML::Node n = node_[key];
    if (!n || n.IsNull()) Fail(key, "missing; this field is required");
    return n;
  }

  YAML::Node node_;
  std::string file_, path_;
  std::set<std::string> used_;
};

}  // namespace forcesim
