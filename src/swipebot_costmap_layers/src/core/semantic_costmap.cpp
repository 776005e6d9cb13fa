#include "swipebot_costmap_layers/semantic_costmap.h"

#include <cmath>
#include <stdexcept>

namespace swipebot_costmap_layers
{
namespace
{
/// Cells before a LIDAR return that its ray does not prove free (the surface's own cells).
constexpr double kFreeMarginCells = 1.5;
}  // namespace

void CostmapParams::validate() const
{
  auto fail = [](const std::string& what) { throw std::invalid_argument("costmap parameter " + what); };
  if (!(resolution > 0.0))
  {
    fail("resolution must be > 0");
  }
  if (!(size_x_m >= resolution && size_y_m >= resolution))
  {
    fail("size_x / size_y must be at least one cell");
  }
  if (size_x_m / resolution * size_y_m / resolution > 1e8)
  {
    fail("size_x * size_y / resolution^2 exceeds 1e8 cells");
  }
  if (!std::isfinite(origin_x) || !std::isfinite(origin_y))
  {
    fail("origin_x / origin_y must be finite");
  }
  if (!(robot_radius > 0.0))
  {
    fail("robot_radius must be > 0");
  }
  if (!(raytrace_range > 0.0 && obstacle_range > 0.0))
  {
    fail("raytrace_range and obstacle_range must be > 0");
  }
  if (!(scan_max_obstacle_height > scan_min_obstacle_height))
  {
    fail("scan_max_obstacle_height must be > scan_min_obstacle_height");
  }
  if (max_pending_scans < 1)
  {
    fail("max_pending_scans must be >= 1");
  }
  cloud.validate();
  tracker.validate();
}

SemanticCostmap::SemanticCostmap(const CostmapParams& params, swipebot_msgs::SemanticClasses classes)
  : params_(params), classes_(std::move(classes))
{
  params_.validate();
  const int sx = static_cast<int>(std::lround(params_.size_x_m / params_.resolution));
  const int sy = static_cast<int>(std::lround(params_.size_y_m / params_.resolution));
  layered_.resizeMap(sx, sy, params_.resolution, params_.origin_x, params_.origin_y);
  layered_.world().classes = &classes_;
  layered_.world().robot_radius = params_.robot_radius;
  pipeline_.configure(params_.cloud, classes_);
  tracker_.configure(params_.tracker, classes_);
}

void SemanticCostmap::addLayer(const std::shared_ptr<Layer>& layer, const std::string& name, const ParamReader& params)
{
  layer->initialize(&layered_, name, params);
  layered_.addLayer(layer);
}

std::vector<Cluster> SemanticCostmap::addCloud(const CloudView& cloud, const Eigen::Isometry3f& cloud_to_map,
                                               double stamp_s, CloudStats* stats)
{
  std::vector<Cluster> clusters = pipeline_.process(cloud, cloud_to_map, layered_.master(), layered_.world(), stats);
  tracker_.mergeMislabelledParts(clusters);
  tracker_.update(clusters, stamp_s, layered_.master(), layered_.world());
  if (!last_scan_.ends.empty())
  {
    tracker_.growWithScan(last_scan_, layered_.world());  // keep the LIDAR completion between scans
  }
  return clusters;
}

void SemanticCostmap::addScan(const ScanInput& scan)
{
  WorldModel& world = layered_.world();
  const CostmapGrid& grid = layered_.master();
  ScanObservation obs;
  obs.origin = Point2{ scan.sensor_x, scan.sensor_y };
  obs.ends.reserve(scan.ranges.size());
  obs.hit.reserve(scan.ranges.size());
  int oi, oj;
  const bool origin_in = grid.worldToMap(scan.sensor_x, scan.sensor_y, oi, oj);
  const int max_cells = static_cast<int>(std::ceil(params_.raytrace_range / grid.resolution())) + 2;
  const std::uint32_t epoch = world.epoch;
  // The unit rays at scan angles 0 and +90 degrees in the horizontal frame (u along sensor_yaw, v to its left) and
  // z: x = (hx, 0, tilt_x), y = (p, q, tilt_y), orthonormal. Level: hx = q = 1, p = 0.
  const double hx = std::sqrt(std::max(0.0, 1.0 - scan.tilt_x * scan.tilt_x));
  const double p = hx > 1e-9 ? -scan.tilt_x * scan.tilt_y / hx : 0.0;
  const double q = std::sqrt(std::max(0.0, 1.0 - scan.tilt_y * scan.tilt_y - p * p));
  for (std::size_t k = 0; k < scan.ranges.size(); ++k)
  {
    const float r = scan.ranges[k];
    if (std::isnan(r) || r < scan.range_min)
    {
      continue;  // no information (REP-117: NaN / below range_min)
    }
    const double local = scan.angle_min + k * scan.angle_increment;
    const double c = std::cos(local), s = std::sin(local);
    const double along = c * hx + s * p, across = s * q;  // the ray's horizontal part
    const double horizontal = std::hypot(along, across);
    const bool returned = std::isfinite(r) && r <= scan.range_max && r <= params_.obstacle_range;
    const double climb = c * scan.tilt_x + s * scan.tilt_y;  // map z gained per metre of range
    if (returned)
    {
      // A ray falling below scan_min_obstacle_height met the floor (a tipped scanner), one rising above
      // scan_max_obstacle_height passed over every obstacle: neither marks, nor is it free evidence. A level ray is
      // kept whatever the scanner's height in tf.
      const double z = scan.sensor_z + r * climb;
      if ((climb < 0.0 && z < params_.scan_min_obstacle_height) ||
          (climb > 0.0 && z > params_.scan_max_obstacle_height))
      {
        continue;
      }
    }
    const double reach =
        std::min<double>(std::isfinite(r) ? r * horizontal : params_.raytrace_range, params_.raytrace_range);
    const double a = scan.sensor_yaw + std::atan2(across, along);
    const double ex = scan.sensor_x + reach * std::cos(a);
    const double ey = scan.sensor_y + reach * std::sin(a);
    obs.ends.push_back(Point2{ ex, ey });
    obs.hit.push_back(returned && r * horizontal <= params_.raytrace_range ? 1 : 0);
    if (!origin_in)
    {
      continue;
    }
    // Free evidence stops short of a return: an oblique ray crosses the cells that straddle the
    // surface it hits just before its end cell, and those cells hold the object's edge.
    const double free_reach = obs.hit.back() ? std::max(0.0, reach - kFreeMarginCells * grid.resolution()) : reach;
    int ei, ej;
    grid.worldToMap(scan.sensor_x + free_reach * std::cos(a), scan.sensor_y + free_reach * std::sin(a), ei, ej);
    raytraceLine(grid, oi, oj, ei, ej, max_cells,
                 [&](int i, int j) { world.lidar_free_epoch[grid.index(i, j)] = epoch; });
  }
  tracker_.growWithScan(obs, world);
  last_scan_ = obs;
  world.pending_scans.push_back(std::move(obs));
  while (world.pending_scans.size() > params_.max_pending_scans)
  {
    world.pending_scans.pop_front();
  }
}

void SemanticCostmap::setRobotPose(double x, double y)
{
  WorldModel& world = layered_.world();
  world.robot = Point2{ x, y };
  world.robot_valid = true;
  // An object the robot drove into was pushed: it moves out of the robot's disc. Then the disc
  // holds no object: cells of an object it still overlaps (the robot's centre inside it) are
  // where the robot pushed it from.
  tracker_.pushOutOfRobot(world);
  const CostmapGrid& grid = layered_.master();
  rasterizePolygon(grid, Polygon{ Point2{ x, y } }, params_.robot_radius,
                   [&](int i, int j) { world.free_epoch[grid.index(i, j)] = world.epoch; });
}

void SemanticCostmap::update()
{
  const WorldModel& w = layered_.world();
  layered_.updateMap(w.robot.x, w.robot.y);
}

void SemanticCostmap::clear()
{
  layered_.reset();
  last_scan_ = ScanObservation{};
}

bool SemanticCostmap::setObjectState(std::uint32_t id, std::uint8_t state, std::string& message)
{
  return tracker_.setState(layered_.world(), id, state, message);
}

}  // namespace swipebot_costmap_layers
