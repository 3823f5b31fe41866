# The study library called directly (whirl_study): the study file, shards, onsets, input copies, generated models.
whirl_add_test(test_study_lib whirl_study test_study_lib.cpp)
target_link_libraries(test_study_lib PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
