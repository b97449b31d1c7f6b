#include "scenarios/offline/yarp_joint_data.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace forcesim::scenarios::offline {
namespace {

// The bottle's top level: its vectors in order, and the tag after each (-1: none, 0 [fail], 1 [ok]).
struct BottleVectors {
  std::vector<std::vector<double>> vectors;
  std::vector<int> tags;
};

double ParseNumber(const std::string& token) {
  char* end = nullptr;
  const double x = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0' || !std::isfinite(x))
    throw std::runtime_error("expected finite numbers inside the parentheses, got '" + token + "'");
  return x;
}

int ParseTag(const std::string& text, size_t& i) {
  const size_t close = text.find(']', i);
  if (close == std::string::npos) throw std::runtime_error("a '[' without its ']'");
  const std::string vocab = text.substr(i + 1, close - i - 1);
  i = close + 1;
  if (vocab == "ok") return 1;
  if (vocab == "fail") return 0;
  throw std::runtime_error("expected the tag [ok] or [fail] after a vector, got [" + vocab + "]");
}

BottleVectors SplitBottle(const std::string& text) {
  BottleVectors b;
  std::string token;
  bool inside = false;
  auto flush = [&] {
    if (token.empty()) return;
    if (!inside) throw std::runtime_error("expected vectors in parentheses, got '" + token + "' outside them");
    b.vectors.back().push_back(ParseNumber(token));
    token.clear();
  };
  for (size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '(' || c == ')' || c == '[' || std::isspace(static_cast<unsigned char>(c))) flush();
    if (c == '(') {
      if (inside) throw std::runtime_error("expected vectors of numbers, got a nested '('");
      inside = true;
      b.vectors.emplace_back();
      b.tags.push_back(-1);
    } else if (c == ')') {
      if (!inside) throw std::runtime_error("a ')' without its '('");
      inside = false;
    } else if (c == '[') {
      if (inside || b.vectors.empty() || b.tags.back() != -1)
        throw std::runtime_error("expected a tag [ok] or [fail] only after a vector");
      b.tags.back() = ParseTag(text, i);
      continue;
    } else if (!std::isspace(static_cast<unsigned char>(c))) {
      token += c;
    }
    ++i;
  }
  flush();
  if (inside) throw std::runtime_error("a '(' without its ')'");
  return b;
}

}  // namespace

JointDataSample ParseJointData(const std::string& bottle_text) {
  const BottleVectors b = SplitBottle(bottle_text);
  JointDataSample s;
  s.vectors = static_cast<int>(b.vectors.size());
  int tagged = 0;
  for (int t : b.tags) tagged += t >= 0;
  const bool with_tags = s.vectors == 11 && tagged == 11;
  if (!with_tags && !((s.vectors == 10 || s.vectors == 7) && tagged == 0))
    throw std::runtime_error(
        "expected a jointData bottle: 11 vectors each followed by [ok] or [fail], or 10 or 7 "
        "vectors without tags (older YARP); got " +
        std::to_string(s.vectors) + " vectors and " + std::to_string(tagged) + " tags");
  const int torque = s.vectors == 7 ? 3 : 6;  // before the motor fields, torque was the 4th vector
  s.joint_position = b.vectors[0];
  s.torque = b.vectors[torque];
  if (with_tags) {
    s.joint_position_valid = b.tags[0] == 1;
    s.torque_valid = b.tags[torque] == 1;
  }
  return s;
}

}  // namespace forcesim::scenarios::offline
