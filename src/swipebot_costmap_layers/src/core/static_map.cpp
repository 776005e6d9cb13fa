#include "swipebot_costmap_layers/static_map.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "swipebot_costmap_layers/cost_values.h"

namespace swipebot_costmap_layers
{
namespace
{
/// Next PGM header token, skipping '#' comments.
std::string token(std::istream& in)
{
  std::string t;
  while (in >> t)
  {
    if (t[0] != '#')
    {
      return t;
    }
    std::string rest;
    std::getline(in, rest);
  }
  return "";
}

std::vector<std::uint8_t> readPgm(const std::string& path, int& w, int& h)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw std::runtime_error(path + ": cannot open");
  }
  const std::string magic = token(in);
  if (magic != "P5" && magic != "P2")
  {
    throw std::runtime_error(path + ": not a PGM (P5/P2) image");
  }
  try
  {
    w = std::stoi(token(in));
    h = std::stoi(token(in));
    const int maxval = std::stoi(token(in));
    if (w <= 0 || h <= 0 || maxval <= 0 || maxval > 255)
    {
      throw std::runtime_error("bad header");
    }
    std::vector<std::uint8_t> pix(static_cast<std::size_t>(w) * h);
    if (magic == "P5")
    {
      in.get();  // the single whitespace after maxval
      in.read(reinterpret_cast<char*>(pix.data()), static_cast<std::streamsize>(pix.size()));
      if (in.gcount() != static_cast<std::streamsize>(pix.size()))
      {
        throw std::runtime_error("truncated pixel data");
      }
    }
    else
    {
      for (auto& p : pix)
      {
        p = static_cast<std::uint8_t>(std::stoi(token(in)));
      }
    }
    if (maxval != 255)
    {
      for (auto& p : pix)
      {
        p = static_cast<std::uint8_t>(std::lround(p * 255.0 / maxval));
      }
    }
    return pix;
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error(path + ": " + e.what());
  }
}
}  // namespace

std::uint8_t StaticMap::costAt(double x, double y) const
{
  const int i = static_cast<int>(std::floor((x - origin_x) / resolution));
  const int j = static_cast<int>(std::floor((y - origin_y) / resolution));
  if (i < 0 || j < 0 || i >= width || j >= height)
  {
    return kNoInformation;
  }
  return costs[static_cast<std::size_t>(j) * width + i];
}

StaticMap loadStaticMap(const std::string& yaml_path)
{
  YAML::Node y;
  try
  {
    y = YAML::LoadFile(yaml_path);
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error(yaml_path + ": " + e.what());
  }
  StaticMap map;
  std::string image;
  double occupied = 0.65, free = 0.196;
  bool negate = false;
  try
  {
    image = y["image"].as<std::string>();
    map.resolution = y["resolution"].as<double>();
    const auto origin = y["origin"].as<std::vector<double>>();
    if (origin.size() != 3)
    {
      throw std::runtime_error("origin must be [x, y, yaw]");
    }
    map.origin_x = origin[0];
    map.origin_y = origin[1];
    if (std::abs(origin[2]) > 1e-9)
    {
      throw std::runtime_error("origin yaw must be 0 (rotated maps are not supported)");
    }
    if (y["negate"])
    {
      negate = y["negate"].as<int>() != 0;
    }
    if (y["occupied_thresh"])
    {
      occupied = y["occupied_thresh"].as<double>();
    }
    if (y["free_thresh"])
    {
      free = y["free_thresh"].as<double>();
    }
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error(yaml_path + ": " + e.what());
  }
  if (!(map.resolution > 0.0))
  {
    throw std::runtime_error(yaml_path + ": resolution must be > 0");
  }
  if (image.empty() || image[0] != '/')
  {
    const auto slash = yaml_path.find_last_of('/');
    image = (slash == std::string::npos ? std::string() : yaml_path.substr(0, slash + 1)) + image;
  }
  const std::vector<std::uint8_t> pix = readPgm(image, map.width, map.height);
  map.costs.resize(pix.size());
  for (int r = 0; r < map.height; ++r)
  {
    for (int c = 0; c < map.width; ++c)
    {
      const double v = pix[static_cast<std::size_t>(r) * map.width + c];
      const double occ = negate ? v / 255.0 : (255.0 - v) / 255.0;
      const std::uint8_t cost = occ > occupied ? kLethalObstacle : occ < free ? kFreeSpace : kNoInformation;
      map.costs[static_cast<std::size_t>(map.height - 1 - r) * map.width + c] = cost;  // image row 0 = top
    }
  }
  return map;
}

}  // namespace swipebot_costmap_layers
