<library path="lib/libswipebot_costmap_layers_plugins">
  <class name="swipebot_costmap_layers::StaticLayer" type="swipebot_costmap_layers::StaticLayer" base_class_type="swipebot_costmap_layers::Layer">
    <description>LIDAR obstacles marked and cleared by ray tracing (lethal unless explained by a tracked object), optional map_server static map.</description>
  </class>
  <class name="swipebot_costmap_layers::MovableLayer" type="swipebot_costmap_layers::MovableLayer" base_class_type="swipebot_costmap_layers::Layer">
    <description>Cells of movable objects (box, trash can, food trolley), tagged with object id, non-lethal cost from the push cost.</description>
  </class>
  <class name="swipebot_costmap_layers::UnmovableLayer" type="swipebot_costmap_layers::UnmovableLayer" base_class_type="swipebot_costmap_layers::Layer">
    <description>Unmovable classes lethal; fragile classes lethal plus their keep_out_m margin.</description>
  </class>
  <class name="swipebot_costmap_layers::ActionCostLayer" type="swipebot_costmap_layers::ActionCostLayer" base_class_type="swipebot_costmap_layers::Layer">
    <description>Per object cell the push cost in seconds; objects reported too heavy are lethal.</description>
  </class>
  <class name="swipebot_costmap_layers::BackgroundLayer" type="swipebot_costmap_layers::BackgroundLayer" base_class_type="swipebot_costmap_layers::Layer">
    <description>Cells the camera saw as background inside the obstacle height band (walls, unclassified obstacles such as oil barrels: no object to push), on /costmap/background; the master grid is not written.</description>
  </class>
  <class name="swipebot_costmap_layers::InflationLayer" type="swipebot_costmap_layers::InflationLayer" base_class_type="swipebot_costmap_layers::Layer">
    <description>costmap_2d inflation of lethal cells; movable objects inflated by their push cost, never lethal.</description>
  </class>
</library>
