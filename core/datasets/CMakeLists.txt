# pfslam_datasets: every dataset source the apps offer (io's file loaders and the
# simulator, registered alike) and openDataset(). Above io and sim, so loaders depend
# on neither the simulator nor the writers of engine results.
add_library(pfslam_datasets STATIC open_dataset.cpp)
pfslam_target_headers(pfslam_datasets)
target_link_libraries(pfslam_datasets
  PUBLIC pfslam_io
  PRIVATE pfslam_sim pfslam_common pfslam_warnings)
