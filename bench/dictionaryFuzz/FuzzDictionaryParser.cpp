// libFuzzer target for the dictionary parser (src/io/DictionaryParser.cpp): any input must
// either parse or throw spherule::Error; a crash, a hang, a sanitizer report or any other
// exception is a finding. Built only with -DSPHERULE_FUZZ=ON and clang (run.sh does both).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "io/Dictionary.hpp"

namespace {

// Every accessor on every entry, as the solver's readers would call them: the parsed form
// must stay consistent whatever the text was.
void walk(const spherule::Dictionary& dict, int depth)
{
    for (const std::string& key : dict.keys()) {
        (void)dict.where(key);
        (void)dict.valueString(key);
        if (dict.isDict(key)) {
            if (depth < 64) walk(dict.subDict(key), depth + 1);
            continue;
        }
        (void)dict.tokens(key);
        auto tolerated = [](auto&& read) {
            try {
                read();
            } catch (const spherule::Error&) {  // a value of another type: a located error
            }
        };
        tolerated([&] { (void)dict.getScalar(key); });
        tolerated([&] { (void)dict.getInt(key); });
        tolerated([&] { (void)dict.getWord(key); });
        tolerated([&] { (void)dict.getSwitch(key); });
        tolerated([&] { (void)dict.getVector(key); });
        tolerated([&] { (void)dict.getScalarList(key); });
        tolerated([&] { (void)dict.getWordList(key); });
        tolerated([&] { (void)dict.getExpressionList(key); });
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        // Includes resolve beside the display name: a directory that does not exist, so an
        // input cannot make the target read the machine's files through a relative path.
        const spherule::Dictionary dict = spherule::Dictionary::parse(text, "/nonexistent/fuzz/controlDict");
        walk(dict, 0);
        (void)dict.expanded();
    } catch (const spherule::Error&) {
        // Bad input, reported as it should be.
    } catch (const std::exception& e) {
        // Anything else reaches the user as an unlocated message or a terminate.
        std::fprintf(stderr, "not a spherule::Error: %s\n", e.what());
        std::abort();
    }
    return 0;
}
