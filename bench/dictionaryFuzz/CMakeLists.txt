# libFuzzer target of the dictionary parser (SPHERULE_FUZZ=ON, clang only; run.sh builds it).
# The parser's sources are compiled here with the fuzzer's coverage instrumentation rather
# than linked from spherule_io, so nothing else (VTK, the solver) has to be instrumented.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SPHERULE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(parserSources
    ${PROJECT_SOURCE_DIR}/src/core/Error.cpp
    ${PROJECT_SOURCE_DIR}/src/io/Dimensions.cpp
    ${PROJECT_SOURCE_DIR}/src/io/Dictionary.cpp
    ${PROJECT_SOURCE_DIR}/src/io/DictionaryParser.cpp)
add_executable(fuzz_dictionaryParser FuzzDictionaryParser.cpp ${parserSources})
target_include_directories(fuzz_dictionaryParser PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(fuzz_dictionaryParser PRIVATE -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_link_options(fuzz_dictionaryParser PRIVATE -fsanitize=fuzzer,address,undefined)
