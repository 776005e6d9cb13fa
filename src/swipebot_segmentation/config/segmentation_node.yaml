# Parameters of segmentation_node (private namespace ~). Mirrored by
# swipebot_segmentation.params.NodeParams (defaults + validate()); the node refuses to start
# with the reason when a value is invalid.
perception: network        # "network": run the model on /camera/color/image_raw; "oracle": turn the
                           # simulator's /camera/ground_truth/labels into the same outputs (confidence 1.0)
model_path: ""             # model file (.pt, see MODEL_CARD.md); "" = the shipped models/lraspp_mobilenet_v3_large_rgbd.pt.
                           # Unused in oracle mode.
semantic_classes: ""       # semantic_classes.yaml; "" = swipebot_msgs' shipped file. The model's class
                           # count must equal its num_classes or the node refuses to start
input_width: 0             # network input size in pixels; 0 (with input_height 0) = the size the model
input_height: 0            # was trained at (its metadata; 320x240 for the shipped model)
device: cpu                # torch device: cpu or cuda[:N]
optimize: true             # trace + freeze the network at the input size (torch.jit, BN folded): ~1/3 faster
num_threads: 1             # torch CPU threads (0 = torch's default). 1: on a shared 2-core CPU two OpenMP threads wait on each other (10x slower measured)
cloud_stride: 2            # /segmentation/points uses every Nth pixel in u and v (2 at 640x480 = 320x240 rays)
min_depth_m: 0.05          # depth outside [min_depth_m, max_depth_m] (and 0 / NaN) is dropped from the cloud
max_depth_m: 10.0
sync_queue_size: 5         # message_filters ApproximateTimeSynchronizer queue per topic
sync_slop_s: 0.05          # largest stamp difference (s) of one synchronised set
overlay_alpha: 0.5         # /segmentation/overlay = (1 - a) * image + a * class colour on non-background pixels
input_timeout_s: 5.0       # warn (naming the silent topics) when no synchronised set arrived for this long
