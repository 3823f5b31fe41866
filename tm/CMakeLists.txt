# whirl_tm: the transfer-matrix set (its members and checks), the TM file (HDF5) and the TM operations (units,
# axes, rotation sense, masks, mass removal, V interpolation). Depends on whirl_common only.
add_library(whirl_tm
  src/set.cpp
  src/file.cpp
  src/ops.cpp
  src/units.cpp)
target_include_directories(whirl_tm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(whirl_tm PUBLIC whirl_common PRIVATE whirl_hdf5_c fmt::fmt)
