# whirl_identify: pulse identification of hub transfer matrices (FFTW) from the Simbody propeller.
add_library(whirl_identify
  src/identify.cpp
  src/tm_set.cpp
  src/sweep.cpp
  src/tm_ops.cpp
  src/linear_tm.cpp)
target_include_directories(whirl_identify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(whirl_identify PUBLIC whirl_propeller whirl_sim whirl_tm whirl_common PUBLIC nlohmann_json::nlohmann_json PRIVATE Eigen3::Eigen PkgConfig::FFTW3 spdlog::spdlog fmt::fmt Threads::Threads)
