// The object tracker (ROS-free): keeps each object's id stable across frames, updates its pose
// when it is seen (pushed objects move), keeps it while unseen (the camera sees ~70 degrees, and
// nothing of an object it is pushing), and forgets it only when its cells are proven free.
#ifndef SWIPEBOT_COSTMAP_LAYERS_OBJECT_TRACKER_H
#define SWIPEBOT_COSTMAP_LAYERS_OBJECT_TRACKER_H

#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "swipebot_costmap_layers/cloud_pipeline.h"
#include "swipebot_costmap_layers/world_model.h"

namespace swipebot_costmap_layers
{
struct TrackerParams
{
  double match_distance{ 0.5 };      ///< m, max centroid distance for a cluster to keep an object's id
                                     ///< (a cluster overlapping an object's camera hull keeps it at any distance)
  double clear_fraction{ 0.5 };      ///< unseen object forgotten when this fraction of its cells is proven free ...
  double trim_min_area{ 0.01 };      ///< ... unless its camera hull's cells not proven free still cover this much
                                     ///< (m^2): then it shrinks to them (0 = forgotten whatever is left)
  double lidar_attach{ 0.04 };       ///< m: a LIDAR segment with lidar_attach_hits hits this close to an
  int lidar_attach_hits{ 3 };        ///<    object's camera hull is a surface of that object
  double lidar_growth{ 0.25 };       ///< m: its hits up to this far from the camera hull join the footprint,
                                     ///<    unless another object's camera hull is nearer
  double lidar_segment_gap{ 0.08 };  ///< m: consecutive hits closer than this are one segment (one surface)
  double lidar_post_size{ 0.05 };    ///< m: a segment no surface of any camera hull, no longer than this, is a
  double lidar_post_reach{ 0.5 };    ///<    thin post (a trolley's leg): it joins the nearest camera hull up to
                                     ///<    lidar_post_reach (m) away (0 = off)
  double part_ratio{ 0.34 };         ///< a cluster with fewer than this fraction of the voxels of the
  double part_gap{ 0.07 };           ///< clusters of one other class within part_gap (m) of it, its centroid
                                     ///< inside their joint hull, is a mislabelled part of that object
  int confirm_frames{ 3 };           ///< a new object is tracked once a cluster of its class has been seen there in
  double confirm_window{ 1.0 };      ///< this many frames, each within confirm_window (s) of the one before (a
                                     ///< candidate); 1 = at first sight. A network's one-frame mislabel (a patch of
                                     ///< wall called "box") then never becomes an object, nor replaces one
  void validate() const;
};

/// An object seen again keeps the `remembered` vertices of its extent that are not proven free (its
/// far side, parts out of view), but it never grows from memory beyond its class's size: nearest
/// to the new `view` first, a remembered vertex joins `view` only while it lies within `max_size`
/// (m, 0 = no limit) of every point already in it. A vertex farther away is stale (where the object
/// was, left in cells no sensor can prove free: inside a wall, in another object's shadow); kept,
/// it would stretch the convex hull a little at every update, and a lethal footprint (an object
/// found too heavy) metres long closes passages the real object leaves open.
void keepRemembered(std::vector<Point2>& view, std::vector<Point2> remembered, double max_size);

class ObjectTracker
{
public:
  void configure(const TrackerParams& params, const swipebot_msgs::SemanticClasses& classes);

  /// Associates this frame's clusters with the tracked objects (world.objects, updated in place),
  /// using world.free_epoch for the current epoch, then advances world.epoch.
  void update(const std::vector<Cluster>& clusters, double stamp_s, const CostmapGrid& grid, WorldModel& world);

  /// Feedback ("object 3 too heavy"). Returns false with `message` set for an unknown id or state.
  /// The camera sees a close object only in part (its field of view is ~54 degrees); the LIDAR
  /// sees its whole near face. Each object's footprint becomes its camera hull plus the hits of
  /// scan segments lying on it (lidar_attach_hits within lidar_attach), up to lidar_growth from the
  /// camera hull; a hit nearer to another object's camera hull is never taken (adjacent objects
  /// keep their own footprints). A thin post that is no object's surface (a segment no longer than
  /// lidar_post_size: a food trolley's leg, while the camera sees its trays only in part) joins the
  /// nearest camera hull up to lidar_post_reach away. Recomputed from the camera hull every scan, so
  /// it never creeps along a wall or into a neighbour.
  void growWithScan(const ScanObservation& scan, WorldModel& world) const;

  /// A rigid object cannot overlap the robot: one whose camera hull the robot's disc (robot at
  /// world.robot, radius world.robot_radius) now enters was pushed, and moves out of the disc along
  /// the line from the robot's centre to its nearest point. While pushing, the camera (too close)
  /// and the LIDAR (its near face only) cannot re-observe the object; this keeps it, its id and its
  /// shape in front of the robot instead of eroding it cell by cell. An object whose hull holds the
  /// robot's centre is left alone (the robot stands where the object was not).
  void pushOutOfRobot(WorldModel& world) const;

  bool setState(WorldModel& world, std::uint32_t id, std::uint8_t state, std::string& message) const;
  void clear(WorldModel& world);
  /// Candidates: clusters that matched no tracked object, seen fewer than confirm_frames times (not in
  /// WorldModel: no layer, planner or display sees them). Their id is 0.
  const std::vector<TrackedObject>& candidates() const
  {
    return candidates_;
  }

  /// Joins each cluster that is a mislabelled part of an object of another class (see part_ratio)
  /// to it: objects do not interpenetrate, a segmentation network's labels do (a patch of a box
  /// called "vase", which also splits the box's own cluster in two).
  void mergeMislabelledParts(std::vector<Cluster>& clusters) const;

private:
  /// growWithScan for a segment (hits [first, second) of scan) that is no object's surface: when it is a thin
  /// post, its hits join grown[o] of the nearest camera hull o within lidar_post_reach.
  void attachPost(const ScanObservation& scan, const std::pair<std::size_t, std::size_t>& seg, const WorldModel& world,
                  std::vector<Polygon>& grown) const;
  void refresh(TrackedObject& obj) const;  ///< state and push cost from class and feedback
  /// Its class is lidar_transparent (an open frame): LIDAR rays through it prove none of its cells free.
  bool lidarTransparent(const TrackedObject& obj) const;
  /// Its class's max_size_m (0 = no limit).
  double maxSize(const TrackedObject& obj) const;
  /// An unseen object with clear_fraction of its cells proven free, whose camera hull's cells not proven free still
  /// cover trim_min_area: its camera hull (and footprint) becomes their hull, and true. The camera sees a far object's
  /// hull stretched along its rays by depth noise (random:162, session 43: 0.30 x 0.37 m round a glass vase 0.16 m
  /// across, 2.6 m away); seen from elsewhere, the floor round the object and rays past it prove the stretch free, and
  /// weighed whole the hull was forgotten while the vase stood there. False (forget it) when less is left. Only the
  /// camera hull is trimmed: the footprint's LIDAR growth (a wall beside the object) is never proven free, and taken
  /// into the camera hull it grew again by lidar_growth every scan (random:66, session 44: a vase's footprint crept
  /// 2.4 m along the wall beside it).
  bool trimToUnproven(TrackedObject& obj, const CostmapGrid& grid, const WorldModel& world) const;
  /// Objects do not interpenetrate: same-class objects, one's camera-hull centroid inside the
  /// other's camera hull, or one a piece of the other (isPieceOf), become the older one.
  void mergeInterpenetrating(std::vector<TrackedObject>& objects) const;
  /// Objects of one class, the smaller with less than part_ratio of the larger's camera-hull area,
  /// within part_gap of it, the two within the class's max_size_m (> 0) of each other: one object
  /// seen in pieces (an open-frame trolley's tray or end seen apart from the rest of it). Two
  /// objects of similar size, or two that do not fit one object's size, stay two; so do two seen
  /// in one frame more than part_gap apart (seen_apart_), however near one is pushed to the other.
  bool isPieceOf(const TrackedObject& a, const TrackedObject& b) const;
  /// Records the pairs of same-class objects seen at stamp_s (both) more than part_gap apart.
  void noteSeenApart(const std::vector<TrackedObject>& objects, double stamp_s);
  double freeFraction(const TrackedObject& obj, const CostmapGrid& grid, const WorldModel& world) const;
  /// For each cluster flagged in `unmatched` (no tracked object took it): true when it confirms a new object
  /// (confirm_frames reached, its candidate then removed; times_seen[c] = the candidate's count). The other
  /// unmatched clusters update or start candidates; candidates not seen within confirm_window are dropped.
  std::vector<bool> confirm(const std::vector<Cluster>& clusters, const std::vector<bool>& unmatched, double stamp_s,
                            std::vector<int>& times_seen);

  TrackerParams params_;
  std::vector<TrackedObject> candidates_;
  const swipebot_msgs::SemanticClasses* classes_{ nullptr };
  std::uint32_t next_id_{ 1 };
  /// Ids (lower first) of same-class objects once seen in one frame more than part_gap apart: two
  /// objects, never pieces of one (random:150: a box pushed into a partly seen neighbour took it in).
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen_apart_;
};

}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_OBJECT_TRACKER_H
