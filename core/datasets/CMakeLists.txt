# pfslam_datasets: every dataset source the apps offer (io's file loaders and the
# simulator, registered alike) and openDataset(). Above io and sim, so loaders depend
# on neither the simulator nor the writers of engine results.
add_library(pfslam_datasets STATIC open_dataset.cpp)
target_include_directories(pfslam_datasets PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_datasets
  PUBLIC pfslam_io
  PRIVATE pfslam_sim pfslam_common pfslam_warnings)
