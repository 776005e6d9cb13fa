#include "synthetic_scene.h"

#include <cmath>
#include <cstring>
#include <limits>

namespace swipebot_costmap_layers
{
namespace synthetic
{
namespace
{
/// Slab test: distance along a unit ray to the box, or +inf.
double hitBox(const Box& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d)
{
  double t0 = 0.0;
  double t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    if (std::abs(d[a]) < 1e-12)
    {
      if (o[a] < b.min[a] || o[a] > b.max[a])
      {
        return std::numeric_limits<double>::infinity();
      }
      continue;
    }
    double ta = (b.min[a] - o[a]) / d[a];
    double tb = (b.max[a] - o[a]) / d[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1)
    {
      return std::numeric_limits<double>::infinity();
    }
  }
  return t0 > 1e-9 ? t0 : std::numeric_limits<double>::infinity();
}
}  // namespace

Eigen::Isometry3d cameraToMap(const Scene& scene, const Camera& cam)
{
  Eigen::Isometry3d map_base = Eigen::Isometry3d::Identity();
  map_base.translate(Eigen::Vector3d(scene.robot_x, scene.robot_y, 0.0));
  map_base.rotate(Eigen::AngleAxisd(scene.robot_yaw, Eigen::Vector3d::UnitZ()));
  Eigen::Isometry3d base_link_cam = Eigen::Isometry3d::Identity();
  base_link_cam.translate(Eigen::Vector3d(cam.forward_m, 0.0, cam.height_m));
  base_link_cam.rotate(Eigen::AngleAxisd(cam.pitch_rad, Eigen::Vector3d::UnitY()));
  Eigen::Matrix3d link_opt;
  link_opt << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // columns: optical x, y, z in camera_link
  Eigen::Isometry3d opt = Eigen::Isometry3d::Identity();
  opt.linear() = link_opt;
  return map_base * base_link_cam * opt;
}

std::size_t renderCloud(const Scene& scene, const Camera& cam, std::vector<std::uint8_t>& data)
{
  const Eigen::Isometry3d t = cameraToMap(scene, cam);
  const Eigen::Vector3d o = t.translation();
  data.assign(static_cast<std::size_t>(cam.width) * cam.height * 20, 0);
  std::size_t n = 0;
  const double cx = cam.width / 2.0;
  const double cy = cam.height / 2.0;
  for (int v = 0; v < cam.height; ++v)
  {
    for (int u = 0; u < cam.width; ++u)
    {
      const Eigen::Vector3d ray_opt((u - cx) / cam.fx, (v - cy) / cam.fy, 1.0);
      const Eigen::Vector3d d = (t.linear() * ray_opt).normalized();
      double best = std::numeric_limits<double>::infinity();
      std::uint32_t label = 0;
      if (d.z() < -1e-9)
      {
        best = -o.z() / d.z();  // floor
      }
      for (const Box& b : scene.boxes)
      {
        const double tb = hitBox(b, o, d);
        if (tb < best)
        {
          best = tb;
          label = b.label;
        }
      }
      if (!(best <= cam.max_range))
      {
        continue;
      }
      // Optical-frame point: the ray in optical coordinates scaled to the hit distance.
      const Eigen::Vector3f p = (ray_opt.normalized() * best).cast<float>();
      const float conf = 1.0f;
      std::uint8_t* q = data.data() + n * 20;
      std::memcpy(q + 0, &p.x(), 4);
      std::memcpy(q + 4, &p.y(), 4);
      std::memcpy(q + 8, &p.z(), 4);
      std::memcpy(q + 12, &label, 4);
      std::memcpy(q + 16, &conf, 4);
      ++n;
    }
  }
  data.resize(n * 20);
  return n;
}

Camera scaled(const Camera& cam, int width, int height)
{
  Camera c = cam;
  c.fx = cam.fx * width / cam.width;
  c.fy = cam.fy * height / cam.height;
  c.width = width;
  c.height = height;
  return c;
}

CloudView viewOf(const std::vector<std::uint8_t>& data)
{
  CloudView v;
  v.data = data.data();
  v.point_step = 20;
  v.num_points = data.size() / 20;
  v.x_offset = 0;
  v.y_offset = 4;
  v.z_offset = 8;
  v.label_offset = 12;
  v.label_type = CloudView::LabelType::kUint32;
  v.confidence_offset = 16;
  return v;
}

ScanInput renderScan(const Scene& scene, double laser_z, double range_max, double pitch)
{
  ScanInput s;
  s.sensor_x = scene.robot_x + 0.17 * std::cos(scene.robot_yaw);
  s.sensor_y = scene.robot_y + 0.17 * std::sin(scene.robot_yaw);
  s.sensor_z = laser_z;
  s.sensor_yaw = scene.robot_yaw;
  s.tilt_x = -std::sin(pitch);  // a pitch about y turns x towards -z; y stays level
  s.angle_min = -135.0 * M_PI / 180.0;
  s.angle_increment = 0.25 * M_PI / 180.0;
  s.range_min = 0.1;
  s.range_max = range_max;
  const int n = 1081;
  const Eigen::Matrix3d rot = (Eigen::AngleAxisd(scene.robot_yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                                  .toRotationMatrix();
  const Eigen::Vector3d o(s.sensor_x, s.sensor_y, laser_z);
  for (int k = 0; k < n; ++k)
  {
    const double a = s.angle_min + k * s.angle_increment;
    const Eigen::Vector3d d = rot * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    double best = d.z() < 0.0 ? -laser_z / d.z() : std::numeric_limits<double>::infinity();  // the floor
    for (const Box& b : scene.boxes)
    {
      best = std::min(best, hitBox(b, o, d));
    }
    s.ranges.push_back(best <= range_max ? static_cast<float>(best) : std::numeric_limits<float>::infinity());
  }
  return s;
}

}  // namespace synthetic
}  // namespace swipebot_costmap_layers
