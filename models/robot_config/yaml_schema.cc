#include "models/robot_config/yaml_schema.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace forcesim::robot {
namespace {

bool IsContainer(YamlType t) {
  return t == YamlType::kMap || t == YamlType::kList || t == YamlType::kBooleanOrMap || t == YamlType::kStringOrMap;
}

bool HasFreeNames(YamlType t) {
  return t == YamlType::kMapOfNumbers || t == YamlType::kMapOfVector3 || t == YamlType::kMapOfMaps;
}

// The table path of a field's parent: "a.b" -> "a", "pushes[].force" -> "pushes[]", "a" -> "".
std::string ParentPath(const std::string& path) {
  const size_t dot = path.rfind('.');
  return dot == std::string::npos ? std::string() : path.substr(0, dot);
}

// The entry a parent path stands for: "pushes[]" is the list "pushes".
std::string ContainerPath(const std::string& parent) {
  if (parent.size() >= 2 && parent.compare(parent.size() - 2, 2, "[]") == 0) return parent.substr(0, parent.size() - 2);
  return parent;
}

// The shortest text that reads back as the same double.
std::string ShortestNumberText(double v) {
  std::ostringstream text;
  for (int digits = 1; digits <= 17; ++digits) {
    text.str("");
    text << std::setprecision(digits) << v;
    double back = 0;
    std::istringstream(text.str()) >> back;
    if (back == v) break;
  }
  return text.str();
}

const char* TypeName(YamlType t) {
  switch (t) {
    case YamlType::kString:
      return "string";
    case YamlType::kNumber:
      return "number";
    case YamlType::kInteger:
      return "integer";
    case YamlType::kUnsigned64:
      return "integer";
    case YamlType::kBoolean:
      return "true or false";
    case YamlType::kVector3:
      return "[x, y, z]";
    case YamlType::kNumberOrVector3:
      return "number or [x, y, z]";
    case YamlType::kStringList:
      return "list of names";
    case YamlType::kStringOrList:
      return "name or list of names";
    case YamlType::kPairList:
      return "list of [a, b]";
    case YamlType::kMap:
      return "map";
    case YamlType::kList:
      return "list of maps";
    case YamlType::kBooleanOrMap:
      return "true, false or map";
    case YamlType::kStringOrMap:
      return "name or map";
    case YamlType::kMapOfNumbers:
      return "map: name → number";
    case YamlType::kMapOfVector3:
      return "map: name → [x, y, z]";
    case YamlType::kMapOfMaps:
      return "map: name → map";
  }
  return "";
}

// The value constraints in words: "> 0", "0 to 32", "one of: a, b", then the table's own words.
std::string ConstraintText(const YamlField& f) {
  std::string text;
  const bool low = std::isfinite(f.minimum), high = std::isfinite(f.maximum);
  if (low && high && !f.exclusive_minimum)
    text = ShortestNumberText(f.minimum) + " to " + ShortestNumberText(f.maximum);
  else if (low && high)
    text = "> " + ShortestNumberText(f.minimum) + ", ≤ " + ShortestNumberText(f.maximum);
  else if (low)
    text = (f.exclusive_minimum ? "> " : "≥ ") + ShortestNumberText(f.minimum);
  else if (high)
    text = "≤ " + ShortestNumberText(f.maximum);
  if (!f.choices.empty()) {
    text += text.empty() ? "one of: " : "; one of: ";
    for (size_t i = 0; i < f.choices.size(); ++i) text += (i ? ", " : "") + f.choices[i];
  }
  if (!f.constraint.empty()) text += (text.empty() ? "" : "; ") + f.constraint;
  return text;
}

std::string MarkdownCell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string JsonString(const std::string& text) {
  std::ostringstream out;
  out << '"';
  for (unsigned char c : text) {
    if (c == '"' || c == '\\')
      out << '\\' << c;
    else if (c == '\n')
      out << "\\n";
    else if (c < 0x20)
      out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c) << std::dec;
    else
      out << c;
  }
  out << '"';
  return out.str();
}

// A literal default as JSON, by the field's type.
std::string JsonDefault(const YamlField& f) {
  const YAML::Node n = YAML::Load(f.default_value);
  switch (f.type) {
    case YamlType::kNumber:
    case YamlType::kInteger:
    case YamlType::kUnsigned64:
      return ShortestNumberText(n.as<double>());
    case YamlType::kBoolean:
    case YamlType::kBooleanOrMap:
      return n.as<bool>() ? "true" : "false";
    case YamlType::kNumberOrVector3:
    case YamlType::kVector3: {
      if (n.IsScalar()) return ShortestNumberText(n.as<double>());
      std::string v = "[";
      for (size_t i = 0; i < n.size(); ++i) v += (i ? ", " : "") + ShortestNumberText(n[i].as<double>());
      return v + "]";
    }
    case YamlType::kStringList: {
      std::string v = "[";
      for (size_t i = 0; i < n.size(); ++i) v += (i ? ", " : "") + JsonString(n[i].as<std::string>());
      return v + "]";
    }
    case YamlType::kMap:
    case YamlType::kMapOfNumbers:
    case YamlType::kMapOfVector3:
    case YamlType::kMapOfMaps:
      return "{}";
    case YamlType::kList:
      return "[]";
    default:
      return JsonString(f.default_value);
  }
}

std::string Bounds(const YamlField& f, const std::string& indent) {
  std::string b;
  if (std::isfinite(f.minimum))
    b += ",\n" + indent + (f.exclusive_minimum ? "\"exclusiveMinimum\": " : "\"minimum\": ") +
         ShortestNumberText(f.minimum);
  if (std::isfinite(f.maximum)) b += ",\n" + indent + "\"maximum\": " + ShortestNumberText(f.maximum);
  return b;
}

std::string Description(const YamlField& f) {
  std::string d = f.doc;
  if (!f.unit.empty()) d += " [" + f.unit + "]";
  const std::string c = ConstraintText(f);
  if (!c.empty()) d += ". Constraint: " + c;
  if (!f.default_value.empty()) d += ". Default: " + f.default_value;
  return d;
}

class JsonSchemaWriter {
 public:
  explicit JsonSchemaWriter(const YamlSchema& schema) : schema_(schema) {}

  std::string Object(const std::string& parent, const std::string& indent) const {
    std::string properties, required;
    for (const YamlField* child : schema_.Children(parent)) {
      properties += (properties.empty() ? "" : ",\n") + indent + "    " + JsonString(child->key()) + ": " +
                    Field(*child, indent + "    ");
      if (child->required()) required += (required.empty() ? "" : ", ") + JsonString(child->key());
    }
    std::string o = "{\n" + indent + "  \"type\": \"object\",\n" + indent + "  \"additionalProperties\": false,\n" +
                    indent + "  \"properties\": {\n" + properties + "\n" + indent + "  }";
    if (!required.empty()) o += ",\n" + indent + "  \"required\": [" + required + "]";
    return o + "\n" + indent + "}";
  }

  std::string Field(const YamlField& f, const std::string& indent) const {
    const std::string in = indent + "  ";
    std::string body = in + "\"description\": " + JsonString(Description(f));
    if (f.literal_default()) body += ",\n" + in + "\"default\": " + JsonDefault(f);
    body += ",\n" + in + Shape(f, in);
    return "{\n" + body + "\n" + indent + "}";
  }

 private:
  // The type part of a field's schema, as members of its object.
  std::string Shape(const YamlField& f, const std::string& in) const {
    const std::string number = "{\"type\": \"number\"" + Inline(Bounds(f, "")) + "}";
    const std::string vector3 = "{\"type\": \"array\", \"items\": " + number + ", \"minItems\": 3, \"maxItems\": 3}";
    const std::string names = "{\"type\": \"array\", \"items\": {\"type\": \"string\"}}";
    switch (f.type) {
      case YamlType::kString:
        return "\"type\": \"string\"" + Choices(f);
      case YamlType::kNumber:
        return "\"type\": \"number\"" + Inline(Bounds(f, ""));
      case YamlType::kInteger:
        return "\"type\": \"integer\"" + Inline(Bounds(f, ""));
      case YamlType::kUnsigned64:
        return "\"type\": \"integer\", \"minimum\": 0, \"maximum\": 18446744073709551615";
      case YamlType::kBoolean:
        return "\"type\": \"boolean\"";
      case YamlType::kVector3:
        return vector3.substr(1, vector3.size() - 2);
      case YamlType::kNumberOrVector3:
        return "\"anyOf\": [" + number + ", " + vector3 + "]";
      case YamlType::kStringList:
        return names.substr(1, names.size() - 2);
      case YamlType::kStringOrList:
        return "\"anyOf\": [{\"type\": \"string\"}, " + names + "]";
      case YamlType::kPairList:
        return "\"type\": \"array\", \"items\": {\"type\": \"array\", \"items\": {\"type\": \"number\"}, \"minItems\": "
               "2, \"maxItems\": 2}";
      case YamlType::kMap:
        return Members(Object(f.path, in.substr(2)));
      case YamlType::kList:
        return "\"type\": \"array\",\n" + in + "\"items\": " + Object(f.path + "[]", in);
      case YamlType::kBooleanOrMap:
        return "\"anyOf\": [{\"type\": \"boolean\"}, " + Object(f.path, in) + "]";
      case YamlType::kStringOrMap:
        return "\"anyOf\": [{\"type\": \"string\"" + Choices(f) + "}, " + Object(f.path, in) + "]";
      case YamlType::kMapOfNumbers:
        return "\"type\": \"object\", \"additionalProperties\": " + number;
      case YamlType::kMapOfVector3:
        return "\"type\": \"object\", \"additionalProperties\": " + vector3;
      case YamlType::kMapOfMaps:
        return "\"type\": \"object\", \"additionalProperties\": {\"type\": \"object\", \"additionalProperties\": "
               "{\"type\": \"number\"}}";
    }
    return "";
  }
  static std::string Inline(const std::string& bounds) {
    std::string out;
    for (char c : bounds) out += c == '\n' ? ' ' : c;
    return out;
  }
  static std::string Choices(const YamlField& f) {
    if (f.choices.empty()) return "";
    std::string e = ", \"enum\": [";
    for (size_t i = 0; i < f.choices.size(); ++i) e += (i ? ", " : "") + JsonString(f.choices[i]);
    return e + "]";
  }
  // An object's members without its braces, to merge into the field's own object.
  static std::string Members(const std::string& object) {
    const size_t open = object.find('{'), close = object.rfind('}');
    std::string inner = object.substr(open + 1, close - open - 1);
    while (!inner.empty() && (inner.front() == '\n' || inner.front() == ' ')) inner.erase(0, 1);
    while (!inner.empty() && (inner.back() == '\n' || inner.back() == ' ')) inner.pop_back();
    return inner;
  }

  const YamlSchema& schema_;
};

}  // namespace

std::string YamlField::key() const {
  const size_t dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

YamlSchema::YamlSchema(std::string title, std::string description, std::vector<YamlField> fields)
    : title_(std::move(title)), description_(std::move(description)), fields_(std::move(fields)) {
  for (size_t i = 0; i < fields_.size(); ++i)
    if (!index_of_path_.emplace(fields_[i].path, i).second)
      throw std::logic_error(title_ + " schema: field '" + fields_[i].path + "' given twice");
  for (const YamlField& f : fields_) {
    const std::string parent = ParentPath(f.path);
    if (parent.empty()) continue;
    const YamlField* container = Find(ContainerPath(parent));
    const bool list_element = parent != ContainerPath(parent);
    if (!container || (list_element ? container->type != YamlType::kList
                                    : !IsContainer(container->type) || container->type == YamlType::kList))
      throw std::logic_error(title_ + " schema: field '" + f.path + "' has no map or list '" + parent + "' above it");
  }
}

const YamlField* YamlSchema::Find(const std::string& path) const {
  const auto it = index_of_path_.find(path);
  return it == index_of_path_.end() ? nullptr : &fields_[it->second];
}

std::vector<const YamlField*> YamlSchema::Children(const std::string& parent) const {
  std::vector<const YamlField*> children;
  for (const YamlField& f : fields_)
    if (ParentPath(f.path) == parent) children.push_back(&f);
  return children;
}

const YamlField* YamlSchema::FindAncestor(const std::string& path) const {
  for (std::string p = path; !p.empty(); p = ParentPath(p)) {
    if (const YamlField* f = Find(ContainerPath(p))) return HasFreeNames(f->type) || p == path ? f : nullptr;
  }
  return nullptr;
}

std::string YamlSchema::PathOf(const std::string& reader_path, const std::string& key) {
  std::string path;
  for (size_t i = 0; i < reader_path.size(); ++i) {
    if (reader_path[i] != '[') {
      path += reader_path[i];
      continue;
    }
    path += "[]";
    i = reader_path.find(']', i);
    if (i == std::string::npos) break;
  }
  if (key.empty()) return path;
  return path.empty() ? key : path + "." + key;
}

std::string MarkdownReference(const YamlSchema& schema) {
  std::ostringstream md;
  md << "| field | type | default | unit | constraint | meaning |\n| --- | --- | --- | --- | --- | --- |\n";
  for (const YamlField& f : schema.fields()) {
    const std::string value = f.required() ? "required" : "`" + f.default_value + "`";
    md << "| `" << f.path << "` | " << TypeName(f.type) << " | "
       << MarkdownCell(f.default_value.size() && f.default_value[0] == '(' ? f.default_value : value) << " | "
       << MarkdownCell(f.unit) << " | " << MarkdownCell(ConstraintText(f)) << " | " << MarkdownCell(f.doc) << " |\n";
  }
  return md.str();
}

std::string JsonSchema(const YamlSchema& schema) {
  const JsonSchemaWriter writer(schema);
  std::string object = writer.Object("", "");
  const std::string head =
      "{\n  \"$schema\": \"http://json-schema.org/draft-07/schema#\",\n  \"title\": " + JsonString(schema.title()) +
      ",\n  \"description\": " + JsonString(schema.description()) + ",\n";
  return head + object.substr(2) + "\n";
}

}  // namespace forcesim::robot