// Reading YAML maps field by field with the full path of every field in error messages
// ("<file>: controllers[0].gains.kp: expected a number >= 0, got -1"), and rejecting fields that
// were never read (a typo never silently becomes a default). Shared by the scenario and the
// robot configuration loaders. Given the format's schema table (yaml_schema.h), every read is
// checked against it: a field the table lacks, a type other than the table's or a default other
// than the table's is a programming error (std::logic_error), found by the tests that load files.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/robot_config/input_error.h"
#include "models/robot_config/yaml_schema.h"

namespace forcesim::robot {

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
  Fields(const YAML::Node& node, std::string file, std::string path, const YamlSchema* schema = nullptr)
      : node_(node), file_(std::move(file)), path_(std::move(path)), schema_(schema) {
    if (!node_.IsMap()) Fail("", "expected a map of fields");
    std::set<std::string> seen;
    for (const auto& kv : node_) {
      if (!kv.first.IsScalar()) Fail("", "a field's name is " + DescribeYamlValue(kv.first) + "; expected names");
      if (!seen.insert(kv.first.Scalar()).second) Fail(kv.first.Scalar(), "given twice; expected once");
    }
  }

  // The map at `path` below a parent's file, with the parent's schema.
  Fields(const Fields& parent, const YAML::Node& node, std::string path)
      : Fields(node, parent.file_, std::move(path), parent.schema_) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    const std::string field = path_.empty() ? key : (key.empty() ? path_ : path_ + "." + key);
    throw InputError(file_ + ": " + (field.empty() ? "document" : field) + ": " + what);
  }
  std::string Path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& file() const { return file_; }

  bool Has(const std::string& key) const { return static_cast<bool>(node_[key]); }
  YAML::Node Node(const std::string& key) {
    Check(key, {});
    used_.insert(key);
    return node_[key];
  }

  double Number(const std::string& key) {
    Check(key, {YamlType::kNumber, YamlType::kNumberOrVector3});
    return ReadNumber(key);
  }
  double Number(const std::string& key, double fallback) {
    Check(key, {YamlType::kNumber, YamlType::kNumberOrVector3});
    CheckDefault(key, fallback);
    return Has(key) ? ReadNumber(key) : Absent(key, fallback);
  }
  double Positive(const std::string& key, std::optional<double> fallback = std::nullopt) {
    const double v = fallback && !Has(key) ? Number(key, *fallback) : Number(key);
    if (!(v > 0)) Fail(key, "expected a positive number, got " + NumberText(v));
    return v;
  }
  double NonNegative(const std::string& key, double fallback) {
    const double v = Number(key, fallback);
    if (v < 0) Fail(key, "expected a number >= 0, got " + NumberText(v));
    return v;
  }
  int Integer(const std::string& key, int fallback) {
    return Scalar(key, fallback, {YamlType::kInteger, YamlType::kUnsigned64}, "expected an integer, got ");
  }
  bool Boolean(const std::string& key, bool fallback) {
    return Scalar(key, fallback, {YamlType::kBoolean, YamlType::kBooleanOrMap}, "expected true or false, got ");
  }
  std::string String(const std::string& key) {
    Check(key, {YamlType::kString, YamlType::kStringOrMap});
    return ReadString(key);
  }
  std::string String(const std::string& key, const std::string& fallback) {
    Check(key, {YamlType::kString, YamlType::kStringOrMap});
    CheckDefault(key, fallback);
    return Has(key) ? ReadString(key) : Absent(key, fallback);
  }
  Eigen::Vector3d Vector3(const std::string& key) {
    Check(key, {YamlType::kVector3, YamlType::kNumberOrVector3, YamlType::kMapOfVector3});
    return ReadVector3(key);
  }
  Eigen::Vector3d Vector3(const std::string& key, const Eigen::Vector3d& fallback) {
    Check(key, {YamlType::kVector3, YamlType::kNumberOrVector3, YamlType::kMapOfVector3});
    CheckDefault(key, fallback);
    return Has(key) ? ReadVector3(key) : Absent(key, fallback);
  }

  // A list of strings, e.g. [a, b, c].
  std::vector<std::string> StringList(const std::string& key) {
    Check(key, {YamlType::kStringList, YamlType::kStringOrList});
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
  // With a schema, the default hint lists the fields the table has here.
  void RejectUnknown(const std::string& expected = "") const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (!used_.count(key)) Fail(key, "unknown field; " + (expected.empty() ? SpellingHint() : expected));
    }
  }

 private:
  // The reads after the schema check: the value of a present field, or an error naming it.
  double ReadNumber(const std::string& key) {
    const YAML::Node n = Required(key);
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) Fail(key, "expected a finite number");
      return v;
    } catch (const YAML::BadConversion&) {
      Fail(key, "expected a number, got " + DescribeYamlValue(n));
    }
  }
  std::string ReadString(const std::string& key) {
    const YAML::Node n = Required(key);
    if (!n.IsScalar()) Fail(key, "expected a string");
    return n.as<std::string>();
  }
  Eigen::Vector3d ReadVector3(const std::string& key) {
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
  // An absent optional field: noted as read, its default taken.
  template <class T>
  T Absent(const std::string& key, const T& fallback) {
    used_.insert(key);
    return fallback;
  }
  // An optional scalar of type T: the fallback when absent, else its value or an error naming it.
  template <class T>
  T Scalar(const std::string& key, T fallback, std::initializer_list<YamlType> types, const char* expected) {
    Check(key, types);
    CheckDefault(key, fallback);
    if (!Has(key)) return Absent(key, fallback);
    used_.insert(key);
    const YAML::Node n = node_[key];
    try {
      return n.as<T>();
    } catch (const YAML::BadConversion&) {
      Fail(key, expected + DescribeYamlValue(n));
    }
  }
  YAML::Node Required(const std::string& key) {
    used_.insert(key);
    const YAML::Node n = node_[key];
    if (!n || n.IsNull()) Fail(key, "missing; this field is required");
    return n;
  }

  // Against the schema: the field must be in the table (or below a map of free names), of one of
  // `types` (none: any); notes the read.
  void Check(const std::string& key, std::initializer_list<YamlType> types) const {
    if (!schema_) return;
    const std::string path = YamlSchema::PathOf(path_, key);
    const YamlField* field = schema_->Find(path);
    if (!field) {
      const YamlField* above = schema_->FindAncestor(path);
      if (!above) throw std::logic_error(schema_->title() + " schema: no field '" + path + "' (" + file_ + ")");
      return;  // a free name of a map: its value type is the map's
    }
    schema_->NoteRead(path);
    if (types.size() == 0) return;
    for (YamlType t : types)
      if (t == field->type) return;
    throw std::logic_error(schema_->title() + " schema: field '" + path + "' is read as another type than the table's");
  }
  // A default the reader takes must be the table's, when the table gives a literal one.
  const YamlField* LiteralDefault(const std::string& key) const {
    if (!schema_) return nullptr;
    const YamlField* field = schema_->Find(YamlSchema::PathOf(path_, key));
    return field && field->literal_default() ? field : nullptr;
  }
  [[noreturn]] void DefaultDiffers(const YamlField& field) const {
    throw std::logic_error(schema_->title() + " schema: field '" + field.path + "' defaults to " + field.default_value +
                           " in the table, to another value in the reader");
  }
  template <class T>
  void CheckDefault(const std::string& key, const T& fallback) const {
    if (const YamlField* field = LiteralDefault(key))
      if (!(YAML::Load(field->default_value).as<T>() == fallback)) DefaultDiffers(*field);
  }
  void CheckDefault(const std::string& key, const Eigen::Vector3d& fallback) const {
    const YamlField* field = LiteralDefault(key);
    if (!field) return;
    const YAML::Node n = YAML::Load(field->default_value);
    for (int i = 0; i < 3; ++i)
      if (!(n[i].as<double>() == fallback(i))) DefaultDiffers(*field);
  }
  std::string SpellingHint() const {
    if (!schema_) return "check its spelling";
    std::string names;
    for (const YamlField* f : schema_->Children(YamlSchema::PathOf(path_, "")))
      names += (names.empty() ? "" : ", ") + f->key();
    return names.empty() ? "check its spelling" : "check its spelling (fields here: " + names + ")";
  }

  YAML::Node node_;
  std::string file_, path_;
  const YamlSchema* schema_ = nullptr;
  std::set<std::string> used_;
};

}  // namespace forcesim::robot