// planner_bench_runner: times the planner core for bench/bench_astar.py (which runs the peers in the same run).
//   planner_bench_runner astar GRID.npy MODEL REPEATS SX SY GX GY [SX SY GX GY ...]
//       GRID: float32 C-order (rows = y) step factors >= 1, inf = blocked; MODEL: octile | target | mean.
//       Prints one line per query: "query <i> status <s> cost <cells> median_ms <t> expansions <n>".
//   planner_bench_runner replan GRID.npy REPEATS SX SY GX GY
//       Plans once, then replans from a point further along the path on the unchanged grid (the robot
//       moved on): "replan median_ms <t> reused <0|1> cost_equal <0|1>".
//   Times are CPU time of the calling thread (CLOCK_THREAD_CPUTIME_ID).
//   planner_bench_runner controller REPEATS
//       Pure-pursuit + push-supervisor cycles on a 10 m path: "controller mean_us <t>".
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <time.h>

#include "swipebot_planner/astar_planner.h"
#include "swipebot_planner/pure_pursuit.h"
#include "swipebot_planner/push_supervisor.h"

using namespace swipebot_planner;

namespace
{
/** Minimal .npy reader: 2-D little-endian float32, C order. */
bool loadNpy(const std::string& path, SearchGrid* grid)
{
  std::ifstream in(path, std::ios::binary);
  char magic[6];
  if (!in.read(magic, 6) || std::memcmp(magic, "\x93NUMPY", 6) != 0)
  {
    return false;
  }
  unsigned char version[2];
  in.read(reinterpret_cast<char*>(version), 2);
  uint32_t header_len = 0;
  if (version[0] == 1)
  {
    uint16_t len16 = 0;
    in.read(reinterpret_cast<char*>(&len16), 2);
    header_len = len16;
  }
  else
  {
    in.read(reinterpret_cast<char*>(&header_len), 4);
  }
  std::string header(header_len, ' ');
  in.read(&header[0], header_len);
  if (header.find("'<f4'") == std::string::npos || header.find("'fortran_order': False") == std::string::npos)
  {
    return false;
  }
  const size_t p = header.find("'shape': (");
  int rows = 0, cols = 0;
  if (p == std::string::npos || std::sscanf(header.c_str() + p + 10, "%d, %d", &rows, &cols) != 2)
  {
    return false;
  }
  std::vector<float> data(static_cast<size_t>(rows) * cols);
  if (!in.read(reinterpret_cast<char*>(data.data()), data.size() * sizeof(float)))
  {
    return false;
  }
  grid->reset(GridGeometry{ cols, rows, 1.0, 0.0, 0.0 });
  for (int y = 0; y < rows; ++y)
  {
    std::copy_n(&data[static_cast<size_t>(y) * cols], cols, &grid->factor[grid->index(Cell{ 0, y })]);
  }
  return true;
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

/** CPU time of this thread (ms): on a shared, loaded machine wall time mostly measures the neighbours. */
double threadMs()
{
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

template <typename Fn>
double timeMs(Fn fn)
{
  const double t0 = threadMs();
  fn();
  return threadMs() - t0;
}

int astar(int argc, char** argv)
{
  SearchGrid grid;
  if (argc < 6 || !loadNpy(argv[2], &grid))
  {
    std::cerr << "cannot read grid\n";
    return 2;
  }
  AStarParams params;
  params.timeout = 0.0;
  params.start_escape_radius = params.goal_escape_radius = 0.0;
  const std::string model = argv[3];
  params.step_cost = model == "target" ? StepCost::kTarget
                     : model == "mean" ? StepCost::kLengthTimesMean
                                       : StepCost::kLengthTimesTarget;
  const int repeats = std::atoi(argv[4]);
  for (int q = 0, i = 5; i + 3 < argc; i += 4, ++q)
  {
    const Cell start{ std::atoi(argv[i]), std::atoi(argv[i + 1]) },
        goal{ std::atoi(argv[i + 2]), std::atoi(argv[i + 3]) };
    std::vector<double> times;
    PlanResult r;
    for (int k = 0; k < repeats; ++k)
    {
      AStarPlanner planner(params);  // no reuse between repeats: every query is a cold search
      times.push_back(timeMs([&] { r = planner.plan(grid, start, goal); }));
    }
    std::printf("query %d status %d cost %.6f median_ms %.3f expansions %zu\n", q, static_cast<int>(r.status), r.cost,
                median(times), r.expansions);
  }
  return 0;
}

int replan(int argc, char** argv)
{
  SearchGrid grid;
  if (argc < 8 || !loadNpy(argv[2], &grid))
  {
    std::cerr << "cannot read grid\n";
    return 2;
  }
  const int repeats = std::atoi(argv[3]);
  const Cell start{ std::atoi(argv[4]), std::atoi(argv[5]) }, goal{ std::atoi(argv[6]), std::atoi(argv[7]) };
  AStarParams params;
  params.timeout = 0.0;
  AStarPlanner planner(params);
  const PlanResult first = planner.plan(grid, start, goal);
  if (first.status != PlanStatus::kSuccess)
  {
    std::printf("replan status %d\n", static_cast<int>(first.status));
    return 1;
  }
  std::vector<double> times;
  bool reused = true, equal = true;
  for (int k = 0; k < repeats; ++k)
  {
    const Cell next = first.cells[std::min(first.cells.size() - 1, static_cast<size_t>(5 * (k + 1)))];
    PlanResult r;
    times.push_back(timeMs([&] { r = planner.plan(grid, next, goal); }));
    reused = reused && r.reused;
    AStarPlanner fresh(params);
    equal = equal && std::abs(fresh.plan(grid, next, goal).cost - r.cost) <= 1e-3 * r.cost + 1e-6;
  }
  std::printf("replan median_ms %.4f reused %d cost_equal %d\n", median(times), reused ? 1 : 0, equal ? 1 : 0);
  return 0;
}

int controller(int argc, char** argv)
{
  // Mean over a batch of cycles (a per-cycle clock read would cost more than the cycle).
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 10000;
  Path path;
  for (int i = 0; i <= 200; ++i)
  {
    path.emplace_back(0.05 * i, 0.5 * std::sin(0.05 * i));
  }
  PurePursuit pursuit;
  pursuit.setPath(path);
  PushSupervisor supervisor;
  Pose2D pose{ 0.0, 0.0, 0.4 };
  double checksum = 0.0;
  const double total_ms = timeMs(
      [&]
      {
        for (int k = 0; k < repeats; ++k)
        {
          Observation obs;
          obs.now = 0.05 * k;
          obs.has_goal = obs.has_path = obs.currents_valid = true;
          obs.path_object = 3;
          obs.current = 2.0 + (k % 7);
          obs.current_limit = 8.0;
          obs.position = Eigen::Vector2d(pose.x, pose.y);
          const Decision d = supervisor.update(obs);
          const PursuitCommand c = pursuit.compute(
              pose, 0.05, [](const Eigen::Vector2d& p) { return p.x() > 4.0; }, d.pushing ? 0.12 : 0.5);
          pose.x += c.cmd.linear * 0.05 * std::cos(pose.yaw);
          pose.y += c.cmd.linear * 0.05 * std::sin(pose.yaw);
          pose.yaw += c.cmd.angular * 0.05;
          checksum += c.cmd.angular;
          if (k % 400 == 399)
          {
            pose = Pose2D{ 0.0, 0.0, 0.4 };
            pursuit.setPath(path);
          }
        }
      });
  std::printf("controller mean_us %.3f (checksum %.3f)\n", 1e3 * total_ms / repeats, checksum);
  return 0;
}
}  // namespace

int main(int argc, char** argv)
{
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "astar")
  {
    return astar(argc, argv);
  }
  if (mode == "replan")
  {
    return replan(argc, argv);
  }
  if (mode == "controller")
  {
    return controller(argc, argv);
  }
  std::cerr << "usage: planner_bench_runner astar|replan|controller ... (see the source header)\n";
  return 2;
}
