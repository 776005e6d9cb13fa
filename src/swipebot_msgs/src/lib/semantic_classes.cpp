#include "swipebot_msgs/semantic_classes.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>
#include <utility>

namespace swipebot_msgs
{
namespace
{
const std::set<std::string> kRequired = { "id", "name", "movable", "fragile", "push_cost", "color" };
const std::set<std::string> kOptional = { "keep_out_m", "lidar_transparent", "max_size_m" };

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what)
{
  throw SemanticClassesError(source + ": " + key + ": " + what);
}

std::string repr(const YAML::Node& node)
{
  if (node.IsScalar())
    return "'" + node.Scalar() + "'";
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

bool isBoolText(const std::string& s)
{
  static const std::set<std::string> words = { "true", "false", "True", "False", "TRUE", "FALSE",
                                               "yes",  "no",    "Yes",  "No",    "on",   "off" };
  return words.count(s) > 0;
}

long parseInt(const std::string& source, const std::string& key, const YAML::Node& node)
{
  static const std::regex int_re("^[-+]?[0-9]+$");
  if (!node.IsScalar() || !std::regex_match(node.Scalar(), int_re))
    fail(source, key, "expected an integer 0..254, got " + repr(node));
  return std::stol(node.Scalar());
}

double parseNonNegative(const std::string& source, const std::string& key, const YAML::Node& node)
{
  if (!node.IsScalar() || isBoolText(node.Scalar()))
    fail(source, key, "expected a number >= 0, got " + repr(node));
  double value = 0.0;
  try
  {
    value = node.as<double>();
  }
  catch (const YAML::Exception&)
  {
    fail(source, key, "expected a number >= 0, got " + repr(node));
  }
  if (!(value >= 0.0))  // also rejects NaN
    fail(source, key, "expected a number >= 0, got " + repr(node));
  return value;
}

bool parseBool(const std::string& source, const std::string& key, const YAML::Node& node)
{
  if (!node.IsScalar() || !isBoolText(node.Scalar()))
    fail(source, key, "expected true or false, got " + repr(node));
  return node.as<bool>();
}

std::array<std::uint8_t, 3> parseColor(const std::string& source, const std::string& key, const YAML::Node& node)
{
  static const std::regex color_re("^#[0-9a-fA-F]{6}$");
  if (!node.IsScalar() || !std::regex_match(node.Scalar(), color_re))
    fail(source, key, "expected \"#rrggbb\", got " + repr(node));
  const std::string& s = node.Scalar();
  std::array<std::uint8_t, 3> rgb{};
  for (int i = 0; i < 3; ++i)
    rgb[i] = static_cast<std::uint8_t>(std::stoi(s.substr(1 + 2 * i, 2), nullptr, 16));
  return rgb;
}

SemanticClass parseClass(const std::string& source, std::size_t index, const YAML::Node& entry)
{
  const std::string prefix = "classes[" + std::to_string(index) + "]";
  if (!entry.IsMap())
    fail(source, prefix, "expected a mapping, got " + repr(entry));
  for (const auto& kv : entry)
  {
    const std::string key = kv.first.as<std::string>();
    if (!kRequired.count(key) && !kOptional.count(key))
      fail(source, prefix + "." + key,
           "unknown key (allowed: id, name, movable, fragile, push_cost, color, keep_out_m, lidar_transparent, "
           "max_size_m)");
  }
  for (const auto& key : { "id", "name", "movable", "fragile", "push_cost", "color" })
    if (!entry[key])
      fail(source, prefix + "." + key, "missing required key");

  SemanticClass cls;
  const long id = parseInt(source, prefix + ".id", entry["id"]);
  if (id < 0 || id >= kIgnoreLabel)
    fail(source, prefix + ".id", "expected an integer 0..254, got " + repr(entry["id"]));
  cls.id = static_cast<std::uint8_t>(id);

  static const std::regex name_re("^[a-z][a-z0-9_]*$");
  const YAML::Node name = entry["name"];
  if (!name.IsScalar() || !std::regex_match(name.Scalar(), name_re))
    fail(source, prefix + ".name", "expected a lower_snake_case string, got " + repr(name));
  cls.name = name.Scalar();

  cls.movable = parseBool(source, prefix + ".movable", entry["movable"]);
  cls.fragile = parseBool(source, prefix + ".fragile", entry["fragile"]);
  if (cls.movable && cls.fragile)
    fail(source, prefix + ".fragile", "a fragile class cannot be movable (fragile objects are never pushed)");

  const YAML::Node pc = entry["push_cost"];
  if (!pc.IsMap())
    fail(source, prefix + ".push_cost", "expected a mapping with base_s and per_m2_s, got " + repr(pc));
  for (const auto& kv : pc)
  {
    const std::string key = kv.first.as<std::string>();
    if (key != "base_s" && key != "per_m2_s")
      fail(source, prefix + ".push_cost." + key, "unknown key (allowed: base_s, per_m2_s)");
  }
  for (const auto& key : { "base_s", "per_m2_s" })
    if (!pc[key])
      fail(source, prefix + ".push_cost." + key, "missing required key");
  cls.push_cost.base_s = parseNonNegative(source, prefix + ".push_cost.base_s", pc["base_s"]);
  cls.push_cost.per_m2_s = parseNonNegative(source, prefix + ".push_cost.per_m2_s", pc["per_m2_s"]);

  if (entry["keep_out_m"])
    cls.keep_out_m = parseNonNegative(source, prefix + ".keep_out_m", entry["keep_out_m"]);
  if (entry["lidar_transparent"])
    cls.lidar_transparent = parseBool(source, prefix + ".lidar_transparent", entry["lidar_transparent"]);
  if (entry["max_size_m"])
    cls.max_size_m = parseNonNegative(source, prefix + ".max_size_m", entry["max_size_m"]);
  cls.color = parseColor(source, prefix + ".color", entry["color"]);
  return cls;
}

std::vector<SemanticClass> parseRoot(const YAML::Node& root, const std::string& source)
{
  std::vector<SemanticClass> out;
  if (!root.IsMap() || !root["classes"])
    fail(source, "classes", "missing required top-level key");
  for (const auto& kv : root)
  {
    const std::string key = kv.first.as<std::string>();
    if (key != "classes")
      fail(source, key, "unknown top-level key (allowed: classes)");
  }
  const YAML::Node entries = root["classes"];
  if (!entries.IsSequence() || entries.size() == 0)
    fail(source, "classes", "expected a non-empty list");
  std::map<std::uint8_t, std::size_t> seen_ids;
  std::map<std::string, std::size_t> seen_names;
  for (std::size_t i = 0; i < entries.size(); ++i)
  {
    SemanticClass cls = parseClass(source, i, entries[i]);
    const std::string prefix = "classes[" + std::to_string(i) + "]";
    if (seen_ids.count(cls.id))
      fail(source, prefix + ".id",
           "duplicate id " + std::to_string(cls.id) + " (also classes[" + std::to_string(seen_ids[cls.id]) + "])");
    if (seen_names.count(cls.name))
      fail(source, prefix + ".name",
           "duplicate name '" + cls.name + "' (also classes[" + std::to_string(seen_names[cls.name]) + "])");
    seen_ids[cls.id] = i;
    seen_names[cls.name] = i;
    out.push_back(cls);
  }
  if (!seen_ids.count(0))
    fail(source, "classes", "id 0 (background) is required");
  const SemanticClass& background = out[seen_ids[0]];
  if (background.movable || background.fragile)
    fail(source, "classes[" + std::to_string(seen_ids[0]) + "]", "id 0 is background: it cannot be movable or fragile");
  return out;
}

std::string baseName(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

double PushCostModel::seconds(double footprint_area_m2) const
{
  return base_s + per_m2_s * std::max(0.0, footprint_area_m2);
}

SemanticClasses::SemanticClasses(std::vector<SemanticClass> classes, std::string source)
  : classes_(std::move(classes)), source_(std::move(source))
{
  std::sort(classes_.begin(), classes_.end(),
            [](const SemanticClass& a, const SemanticClass& b) { return a.id < b.id; });
  for (std::size_t i = 0; i < classes_.size(); ++i)
    index_by_id_[classes_[i].id] = i;
}

SemanticClasses SemanticClasses::loadString(const std::string& yaml_text, const std::string& source)
{
  YAML::Node root;
  try
  {
    root = YAML::Load(yaml_text);
  }
  catch (const YAML::Exception& e)
  {
    throw SemanticClassesError(source + ": invalid YAML: " + e.what());
  }
  return SemanticClasses(parseRoot(root, source), source);
}

SemanticClasses SemanticClasses::loadFile(const std::string& path)
{
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(path);
  }
  catch (const YAML::BadFile&)
  {
    throw SemanticClassesError(path + ": cannot read");
  }
  catch (const YAML::Exception& e)
  {
    throw SemanticClassesError(path + ": invalid YAML: " + e.what());
  }
  const std::string source = baseName(path);
  return SemanticClasses(parseRoot(root, source), source);
}

const SemanticClass* SemanticClasses::find(std::uint8_t id) const
{
  const auto it = index_by_id_.find(id);
  return it == index_by_id_.end() ? nullptr : &classes_[it->second];
}

const SemanticClass* SemanticClasses::findByName(const std::string& name) const
{
  for (const auto& cls : classes_)
    if (cls.name == name)
      return &cls;
  return nullptr;
}

}  // namespace swipebot_msgs
