// A YAML file format written once, as a table (MuJoCo's XML reader is driven by one schema table
// the same way): every field's path, type, default, unit, constraint and one-line documentation.
// The reader (Fields, yaml_fields.h) checks every field it reads against the table, its type and
// its default; the reference documentation (Markdown) and a JSON Schema for editors are generated
// from it, so that the three cannot drift apart.
#pragma once

#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace forcesim::robot {

enum class YamlType {
  kString,
  kNumber,
  kInteger,
  kUnsigned64,  // an integer from 0 to 2^64 - 1 (a seed)
  kBoolean,
  kVector3,          // [x, y, z]
  kNumberOrVector3,  // one number for all axes, or [x, y, z]
  kStringList,       // [a, b, ...]
  kStringOrList,     // a name, or [a, b, ...]
  kPairList,         // [[a, b], ...] of numbers
  kMap,              // a map of the fields below it in the table
  kList,             // a list of maps of the fields below "<path>[]" in the table
  kBooleanOrMap,     // true, false, or a map of the fields below it
  kStringOrMap,      // one of `choices`, or a map of the fields below it
  kMapOfNumbers,     // free names (links, gains) -> numbers
  kMapOfVector3,     // free names -> [x, y, z]
  kMapOfMaps,        // free names -> maps of numbers (per joint prefix, per law's gains)
};

struct YamlField {
  // From the document's root: keys joined by ".", a list's elements as "[]" ("pushes[].force").
  std::string path;
  YamlType type = YamlType::kString;
  // The YAML of the value the reader takes when the field is absent; "" when the field is
  // required; "(...)" when it depends on other fields (said in words, not checked).
  std::string default_value;
  std::string unit;  // SI; "" for none
  std::string doc;   // one line
  // What a value may be, for the reader's checks, the documentation and the JSON Schema.
  double minimum = -std::numeric_limits<double>::infinity();
  bool exclusive_minimum = false;
  double maximum = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  // the allowed strings; empty: any
  std::string constraint;            // further conditions in words (a link of the scene, ...)

  bool required() const { return default_value.empty(); }
  bool literal_default() const { return !default_value.empty() && default_value[0] != '('; }
  std::string key() const;  // the last part of the path
};

class YamlSchema {
 public:
  // Throws std::logic_error for a path given twice or a field whose parent is not a map or list.
  YamlSchema(std::string title, std::string description, std::vector<YamlField> fields);

  const std::string& title() const { return title_; }
  const std::string& description() const { return description_; }
  const std::vector<YamlField>& fields() const { return fields_; }
  const YamlField* Find(const std::string& path) const;  // nullptr when the table has none
  // The fields directly below `parent` ("" for the root; "pushes[]" for a list's elements).
  std::vector<const YamlField*> Children(const std::string& parent) const;
  // The nearest entry at or above `path` (nullptr: none), for fields below a free-name map.
  const YamlField* FindAncestor(const std::string& path) const;

  // A reader's path and key as a table path: "controllers[2].gains" + "kp" -> "controllers[].gains.kp".
  static std::string PathOf(const std::string& reader_path, const std::string& key);

  // The table paths the readers have read since the last ClearReads(): a test checks that every
  // entry is read by the parser. Guarded: files may be loaded on several threads at once.
  void NoteRead(const std::string& path) const {
    const std::lock_guard<std::mutex> lock(reads_mutex_);
    reads_.insert(path);
  }
  std::set<std::string> reads() const {
    const std::lock_guard<std::mutex> lock(reads_mutex_);
    return reads_;
  }
  void ClearReads() const {
    const std::lock_guard<std::mutex> lock(reads_mutex_);
    reads_.clear();
  }

 private:
  std::string title_, description_;
  std::vector<YamlField> fields_;
  std::map<std::string, size_t> index_of_path_;  // into fields_
  mutable std::mutex reads_mutex_;
  mutable std::set<std::string> reads_;
};

// The table as Markdown: one row per field (field, type, default, unit, constraint, meaning).
std::string MarkdownReference(const YamlSchema& schema);
// The table as a JSON Schema (draft-07): nested objects without unknown fields, types, enums,
// bounds, required fields, defaults and descriptions.
std::string JsonSchema(const YamlSchema& schema);

}  // namespace forcesim::robot