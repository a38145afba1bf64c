# unit tests: dictionary parsing, errors, editor, and the spheruleDict utility
spherule_unit_test(test_dictionary
    DictionaryParseTest.cpp
    DictionaryErrorTest.cpp
    DictionaryEditorTest.cpp
    SpheruleDictTest.cpp
)
target_link_libraries(test_dictionary PRIVATE spherule_io)
add_dependencies(test_dictionary spheruleDict)
target_compile_definitions(test_dictionary PRIVATE SPHERULE_DICT_EXE="$<TARGET_FILE:spheruleDict>")
