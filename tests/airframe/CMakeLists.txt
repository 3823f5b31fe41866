# whirl_airframe: element checks against closed forms, assembly/links/classification, CalculiX cross-check,
# airframe model files and the modal-model export (read back with whirl_nastran and the flutter reader).
# The cross-checks run ccx (Debian package calculix-ccx) and FAIL when it is missing.
whirl_add_test(test_airframe whirl_airframe TIMEOUT 900
  test_airframe_elements.cpp
  test_airframe_assembly.cpp
  test_airframe_file.cpp
  test_airframe_strips.cpp)
target_link_libraries(test_airframe PRIVATE whirl_nastran whirl_inputs whirl_flutter fmt::fmt)
# the CalculiX cross-check of the generic twin's modes (tens of seconds)
whirl_add_test(test_airframe_calculix whirl_airframe TIMEOUT 900 LABEL slow test_airframe_calculix.cpp)
target_link_libraries(test_airframe_calculix PRIVATE whirl_nastran whirl_inputs whirl_flutter fmt::fmt)

# `whirl modes` / `whirl describe` on models/aircraft/ and `whirl flutter` on the tuned configurations (the real binary)
add_executable(test_airframe_cli test_airframe_cli.cpp test_tuned_aircraft.cpp)
target_link_libraries(test_airframe_cli PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json yaml-cpp Eigen3::Eigen)
target_compile_definitions(test_airframe_cli PRIVATE WHIRL_EXE="$<TARGET_FILE:whirl>" WHIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_airframe_cli whirl)
gtest_discover_tests(test_airframe_cli TEST_PREFIX "cli." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli TIMEOUT 300)

# scripts/plot_vgf.py --modes/--closeups and scripts/plot_modeshape.py on `whirl flutter` of the Tuned WF export;
# skipped (77) without matplotlib. PNGs are left in the build tree: tests/airframe/plots/.
add_test(NAME airframe.plot_modeshape
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/plot_modeshape_test.sh $<TARGET_FILE:whirl> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/plots)
set_tests_properties(airframe.plot_modeshape PROPERTIES SKIP_RETURN_CODE 77 LABELS cli TIMEOUT 300)
