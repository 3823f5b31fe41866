# whirl_tm tests: TM files (round trip; rejection of foreign / truncated / altered files), the checksums, and the
# one table of a TM set's members.
add_executable(test_tm test_tm_file.cpp test_tm_checksum.cpp test_tm_members.cpp)
# test_tm_checksum.cpp alters attributes with the HDF5 C API, as another tool would; test_tm_file.cpp checks the
# child-process reads of the HDF5 layer (whirl/hdf5_layer.hpp); the stored fuzz inputs under tests/fuzz/corpus
target_link_libraries(test_tm PRIVATE whirl_tm whirl_hdf5_c GTest::gtest_main)
target_include_directories(test_tm PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(test_tm PRIVATE WHIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_tm DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fast)
