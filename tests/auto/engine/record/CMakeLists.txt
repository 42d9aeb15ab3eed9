vigil_add_test(engine region_analysis SOURCES tst_region_analysis.cpp DEPS vigil_engine vigil_hw)
target_compile_definitions(tst_engine_region_analysis PRIVATE
                           VIGIL_OBJECT_TREE_FILE="${PROJECT_SOURCE_DIR}/resources/object_tree.yml")
