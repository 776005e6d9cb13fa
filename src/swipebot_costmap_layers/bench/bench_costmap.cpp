// bench_costmap (make bench): one 640x480 labelled cloud (307,200 points) through the whole
// update -- transform, height band, per-class voxels, SOR, clustering, tracking, all layers, the
// combined grid -- on a 20 m x 20 m grid at 5 cm; printed next to PCL's VoxelGrid alone on the
// same cloud (the floor) and SOR before downsampling (the naive order), measured in this run.
// Goal: <= 15 ms median.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <functional>
#include <vector>

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "swipebot_costmap_layers/inflation_layer.h"
#include "swipebot_costmap_layers/object_layers.h"
#include "swipebot_costmap_layers/semantic_costmap.h"
#include "swipebot_costmap_layers/static_layer.h"
#include "synthetic_scene.h"

using namespace swipebot_costmap_layers;

namespace
{
double threadCpuMs()
{
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/// Median wall-clock ms; `cpu_ms` gets the median thread CPU time (the 2 cores are shared:
/// wall time includes waiting for a core, CPU time does not).
double medianMs(int runs, const std::function<void()>& fn, double* cpu_ms = nullptr)
{
  std::vector<double> t, c;
  for (int k = 0; k < runs; ++k)
  {
    const double c0 = threadCpuMs();
    const auto a = std::chrono::steady_clock::now();
    fn();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
    c.push_back(threadCpuMs() - c0);
  }
  std::sort(t.begin(), t.end());
  std::sort(c.begin(), c.end());
  if (cpu_ms)
  {
    *cpu_ms = c[c.size() / 2];
  }
  return t[t.size() / 2];
}
}  // namespace

int main(int argc, char** argv)
{
  const std::string classes_path = argc > 1 ? argv[1] : SEMANTIC_CLASSES_YAML;
  synthetic::Scene scene;
  using B = synthetic::Box;
  scene.boxes = {
    B{ { -1.0, 1.5, 0.0 }, { 12.0, 1.6, 2.5 }, 0 },  // corridor walls (background)
    B{ { -1.0, -1.6, 0.0 }, { 12.0, -1.5, 2.5 }, 0 },
    B{ { 12.0, -1.6, 0.0 }, { 12.1, 1.6, 2.5 }, 0 },  // end wall: every pixel returns
    B{ { 1.2, 0.1, 0.0 }, { 1.6, 0.5, 0.45 }, 1 },    // boxes (the camera sees 0.4 to 3.2 m ahead)
    B{ { 1.3, -0.6, 0.0 }, { 1.7, -0.2, 0.3 }, 1 },
    B{ { 2.2, 0.4, 0.0 }, { 2.55, 0.75, 0.7 }, 2 },   // trash can
    B{ { 2.6, -0.4, 0.0 }, { 3.2, 0.2, 0.9 }, 3 },    // food trolley
    B{ { 1.9, -1.0, 0.0 }, { 2.1, -0.8, 0.35 }, 4 },  // glass vase
  };
  synthetic::Camera cam;
  cam.max_range = 30.0;
  std::vector<std::uint8_t> data;
  const std::size_t n = synthetic::renderCloud(scene, cam, data);
  const CloudView view = synthetic::viewOf(data);
  const Eigen::Isometry3f to_map = synthetic::cameraToMap(scene, cam).cast<float>();
  const ScanInput scan = synthetic::renderScan(scene);

  CostmapParams params;  // 20 m x 20 m at 0.05 m, origin (-5, -10): the shipped defaults
  SemanticCostmap costmap(params, swipebot_msgs::SemanticClasses::loadFile(classes_path));
  const MapParamReader none;
  costmap.addLayer(std::make_shared<StaticLayer>(), "static_layer", none);
  costmap.addLayer(std::make_shared<UnmovableLayer>(), "unmovable_layer", none);
  costmap.addLayer(std::make_shared<MovableLayer>(), "movable_layer", none);
  costmap.addLayer(std::make_shared<ActionCostLayer>(), "action_cost_layer", none);
  costmap.addLayer(std::make_shared<InflationLayer>(), "inflation_layer", none);
  costmap.setRobotPose(scene.robot_x, scene.robot_y);

  CloudStats stats;
  double stamp = 0.0;
  auto full = [&]()
  {
    stamp += 0.1;
    costmap.addCloud(view, to_map, stamp, &stats);
    costmap.addScan(scan);
    costmap.update();
  };
  for (int k = 0; k < 3; ++k)
  {
    full();  // warm-up: allocations, first tracking
  }
  double full_cpu = 0.0, voxel_cpu = 0.0, naive_cpu = 0.0;
  const double full_ms = medianMs(31, full, &full_cpu);
  // The same update split in its two halves, for the record.
  const double cloud_ms = medianMs(15,
                                   [&]()
                                   {
                                     stamp += 0.1;
                                     costmap.addCloud(view, to_map, stamp, &stats);
                                   });
  const double layers_ms = medianMs(15,
                                    [&]()
                                    {
                                      costmap.addScan(scan);
                                      costmap.update();
                                    });

  pcl::PointCloud<pcl::PointXYZL>::Ptr raw(new pcl::PointCloud<pcl::PointXYZL>);
  raw->resize(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    pcl::PointXYZL& p = (*raw)[k];
    std::memcpy(&p.x, &data[k * 20], 4);
    std::memcpy(&p.y, &data[k * 20 + 4], 4);
    std::memcpy(&p.z, &data[k * 20 + 8], 4);
    std::memcpy(&p.label, &data[k * 20 + 12], 4);
  }
  const float leaf = static_cast<float>(params.cloud.voxel_leaf);
  pcl::PointCloud<pcl::PointXYZL> out;
  auto voxel_grid = [&]()
  {
    pcl::VoxelGrid<pcl::PointXYZL> vg;
    vg.setInputCloud(raw);
    vg.setLeafSize(leaf, leaf, leaf);
    vg.filter(out);
  };
  auto sor_first = [&]()
  {
    pcl::PointCloud<pcl::PointXYZL>::Ptr kept(new pcl::PointCloud<pcl::PointXYZL>);
    pcl::StatisticalOutlierRemoval<pcl::PointXYZL> sor;
    sor.setInputCloud(raw);
    sor.setMeanK(params.cloud.sor_mean_k);
    sor.setStddevMulThresh(params.cloud.sor_stddev);
    sor.filter(*kept);
    pcl::VoxelGrid<pcl::PointXYZL> vg;
    vg.setInputCloud(kept);
    vg.setLeafSize(leaf, leaf, leaf);
    vg.filter(out);
  };
  const double voxel_ms = medianMs(11, voxel_grid, &voxel_cpu);
  const double naive_ms = medianMs(3, sor_first, &naive_cpu);

  std::printf("bench_costmap: %zu points (640x480), grid %dx%d at %.2f m, %zu objects tracked\n", n,
              costmap.master().sizeX(), costmap.master().sizeY(), costmap.master().resolution(),
              costmap.objects().size());
  std::printf("  per frame: %zu object points -> %zu voxels -> %zu after SOR -> %zu clusters\n", stats.object_points,
              stats.voxels, stats.voxels_after_sor, stats.clusters);
  std::printf("  %-58s %9s %9s %s\n", "median of each", "wall ms", "cpu ms", "ratio (wall)");
  std::printf("  %-58s %9.2f %9.2f\n", "full update (tf, filters, SOR, clusters, tracking, layers)", full_ms, full_cpu);
  std::printf("  %-58s %9.2f %9.2f full / VoxelGrid = %.2f\n", "PCL VoxelGrid alone, same cloud (the floor)", voxel_ms,
              voxel_cpu, full_ms / voxel_ms);
  std::printf("  %-58s %9.2f %9.2f naive / full = %.1fx\n", "SOR then VoxelGrid (the naive order)", naive_ms, naive_cpu,
              naive_ms / full_ms);
  std::printf("  split (wall): cloud -> objects %.2f ms, scan + 5 layers + combined grid %.2f ms\n", cloud_ms,
              layers_ms);
  for (const TrackedObject& o : costmap.objects())
  {
    std::printf("  object %u %s at (%.2f, %.2f), %.3f m^2, %.1f s\n", o.id, o.class_name.c_str(), o.centroid.x,
                o.centroid.y, o.area_m2, o.push_cost_s);
  }
  std::printf("  goal <= 15 ms median: %s (wall %.2f ms = %.0f Hz; cpu %.2f ms)\n", full_ms <= 15.0 ? "met" : "NOT met",
              full_ms, 1000.0 / full_ms, full_cpu);
  return 0;
}
