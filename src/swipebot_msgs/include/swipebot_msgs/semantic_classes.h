// Loader and validator for semantic_classes.yaml (ROS-free: yaml-cpp only).
//
// The format is documented at the top of config/semantic_classes.yaml. Every
// error is a SemanticClassesError whose what() names the file and the key, e.g.
// "semantic_classes.yaml: classes[2].color: expected \"#rrggbb\", got 'red'".
// The same rules as the Python loader (swipebot_msgs.semantic_classes) apply.
#ifndef SWIPEBOT_MSGS_SEMANTIC_CLASSES_H
#define SWIPEBOT_MSGS_SEMANTIC_CLASSES_H

#include <array>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace swipebot_msgs
{
/// Label value reserved for "ignore" in training masks; no class may use it.
constexpr std::uint8_t kIgnoreLabel = 255;

class SemanticClassesError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Seconds to push one object clear: base_s + per_m2_s * footprint area.
struct PushCostModel
{
  double base_s{ 0.0 };
  double per_m2_s{ 0.0 };
  double seconds(double footprint_area_m2) const;
};

struct SemanticClass
{
  std::uint8_t id{ 0 };
  std::string name;
  bool movable{ false };
  bool fragile{ false };
  PushCostModel push_cost;
  double keep_out_m{ 0.0 };                          ///< extra lethal margin around objects, metres
  bool lidar_transparent{ false };                   ///< an open frame: LIDAR rays through it prove nothing free
  double max_size_m{ 0.0 };                          ///< longest extent an object can have, metres (0 = no limit)
  std::array<std::uint8_t, 3> color{ { 0, 0, 0 } };  ///< RGB
};

class SemanticClasses
{
public:
  SemanticClasses() = default;
  /// Takes already-validated classes (any order) and indexes them by id.
  SemanticClasses(std::vector<SemanticClass> classes, std::string source);

  /// Loads and validates a file; throws SemanticClassesError naming file and key.
  static SemanticClasses loadFile(const std::string& path);
  /// Parses YAML text; `source` names it in error messages.
  static SemanticClasses loadString(const std::string& yaml_text, const std::string& source = "<string>");

  /// The class with this id, or nullptr.
  const SemanticClass* find(std::uint8_t id) const;
  /// The class with this name, or nullptr.
  const SemanticClass* findByName(const std::string& name) const;
  /// Classes ordered by id.
  const std::vector<SemanticClass>& classes() const
  {
    return classes_;
  }
  std::size_t size() const
  {
    return classes_.size();
  }
  const std::string& source() const
  {
    return source_;
  }

private:
  std::vector<SemanticClass> classes_;
  std::map<std::uint8_t, std::size_t> index_by_id_;
  std::string source_;
};

}  // namespace swipebot_msgs

#endif  // SWIPEBOT_MSGS_SEMANTIC_CLASSES_H
