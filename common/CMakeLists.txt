# whirl_common: conventions, input schema, errors, logging, atomic output. Used by every library;
# depends on no other whirl library.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_library(whirl_common
  src/schema.cpp
  src/error.cpp
  src/io.cpp
  src/log.cpp
  src/tm_file.cpp
  src/tm_ops.cpp
  src/hdf5_io.cpp
  src/roots.cpp
  src/numbers.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
target_include_directories(whirl_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(whirl_common PUBLIC yaml-cpp fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json)
target_link_libraries(whirl_common PRIVATE Boost::headers)
# TM files (tm_file.hpp) use the HDF5 C API; its headers stay private to this library.
if(TARGET HDF5::HDF5)
  target_link_libraries(whirl_common PRIVATE HDF5::HDF5)
else()
  target_include_directories(whirl_common PRIVATE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(whirl_common PRIVATE ${HDF5_C_LIBRARIES})
  target_compile_definitions(whirl_common PRIVATE ${HDF5_DEFINITIONS})
endif()
