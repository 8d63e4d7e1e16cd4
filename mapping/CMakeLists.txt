# mapping/: pure algorithms. Links Eigen and OpenCV's computational modules only —
# never Asio/Beast, libpng or OpenCV's videoio/highgui (tests/architecture checks it).
add_library(richmap_mapping STATIC
  common/status.h
  sensor/laser_scan.cpp
  sensor/thermal_frame.cpp
  sensor/camera_frame.cpp
  sensor/jpeg_codec.cpp
  sensor/sensor_source.cpp
  sensor/input_gate.cpp
  sensor/sensor_health.cpp
  calibration/camera_model.cpp
  calibration/calibration_file.cpp
  calibration/checkerboard.cpp
  calibration/corner_lattice.cpp
  calibration/intrinsics_solver.cpp
  calibration/laser_camera_solver.cpp
  evaluation/trajectory_metrics.cpp
  grid/occupancy_grid.cpp
  grid/rich_layers.cpp
  grid/hot_zones.cpp
  fusion/beam_projector.cpp
  detection/object_detector.cpp
  detection/lbp_cascade.cpp
  detection/cascade_trainer.cpp
  detection/training_samples.cpp
  detection/detection_scoring.cpp
  fusion/thermal_fusion.cpp
  fusion/rich_map.cpp
  fusion/object_fusion.cpp
  fusion/rich_mapper.cpp
  slam/motion_model.cpp
  slam/scan_matcher.cpp
  slam/correlative_matcher.cpp
  slam/rbpf_slam.cpp
  slam/pose_graph.cpp
  slam/odometry_interpolation.cpp
  slam/point_to_line_matcher.cpp
  slam/graph_slam.cpp
)
target_link_libraries(richmap_mapping PUBLIC
  Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d opencv_objdetect
  PRIVATE PkgConfig::TURBOJPEG)
target_include_directories(richmap_mapping PUBLIC ${CMAKE_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
