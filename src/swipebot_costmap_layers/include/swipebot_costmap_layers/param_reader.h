// Parameter access for layers without ROS: the ROS ring implements it over a NodeHandle
// (~<layer name>/<key>), tests and the benchmark over a std::map.
#ifndef SWIPEBOT_COSTMAP_LAYERS_PARAM_READER_H
#define SWIPEBOT_COSTMAP_LAYERS_PARAM_READER_H

#include <initializer_list>
#include <map>
#include <string>

namespace swipebot_costmap_layers
{
class ParamReader
{
public:
  virtual ~ParamReader() = default;
  /// Each returns false (and leaves `value` alone) when the key is not set.
  virtual bool get(const std::string& key, double& value) const = 0;
  virtual bool get(const std::string& key, int& value) const = 0;
  virtual bool get(const std::string& key, bool& value) const = 0;
  virtual bool get(const std::string& key, std::string& value) const = 0;

  template <typename T>
  T param(const std::string& key, const T& default_value) const
  {
    T v = default_value;
    get(key, v);
    return v;
  }
};

/// Values as strings ("0.5", "true", "map.yaml"); a value that does not parse throws
/// std::invalid_argument naming the key.
class MapParamReader : public ParamReader
{
public:
  MapParamReader() = default;
  MapParamReader(std::initializer_list<std::pair<const std::string, std::string>> values) : values_(values)
  {
  }
  void set(const std::string& key, const std::string& value)
  {
    values_[key] = value;
  }
  bool get(const std::string& key, double& value) const override;
  bool get(const std::string& key, int& value) const override;
  bool get(const std::string& key, bool& value) const override;
  bool get(const std::string& key, std::string& value) const override;

private:
  std::map<std::string, std::string> values_;
};

}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_PARAM_READER_H
