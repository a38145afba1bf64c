// spheruleDict: query and edit dictionary files (CASES.md "Dictionary syntax"), the way
// OpenFOAM's foamDictionary does. No banner: stdout carries the value.
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "io/Dictionary.hpp"
#include "io/DictionaryEditor.hpp"

namespace {

using namespace spherule;
namespace fs = std::filesystem;

const char* const usage =
    "Usage: spheruleDict FILE [OPTIONS]\n"
    "Query or edit an OpenFOAM-syntax dictionary file.\n"
    "\n"
    "Options:\n"
    "  -case DIR      FILE is relative to DIR\n"
    "  -entry a.b     print only the value of entry a.b (a sub-dictionary prints its\n"
    "                 content), macros and includes expanded\n"
    "  -set VALUE     with -entry: replace the value of a.b, or create it (and missing\n"
    "                 sub-dictionaries), keeping every other byte of FILE\n"
    "  -expand        print the whole file with macros and includes expanded\n"
    "  -keywords      print the keywords of the file (or of the -entry sub-dictionary)\n"
    "  -value         accepted for foamDictionary compatibility (-entry prints the value)\n"
    "  -help          print this message\n"
    "\n"
    "Errors go to stderr as FILE:LINE[:COL]: ENTRY: message, with exit status 1.\n";

struct Options {
    std::string file;
    std::string caseDir;
    std::string entry;
    std::string value;
    bool hasEntry = false;
    bool hasSet = false;
    bool expand = false;
    bool keywords = false;
    bool help = false;
};

Options parseArguments(int argc, char** argv)
{
    Options o;
    std::vector<std::string> positional;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const auto argument = [&](const char* name) {
            if (i + 1 >= argc) throw Error(std::string("spheruleDict: option ") + name + " needs an argument (see -help)");
            return std::string(argv[++i]);
        };
        if (a == "-help" || a == "--help" || a == "-h") o.help = true;
        else if (a == "-case") o.caseDir = argument("-case");
        else if (a == "-entry") o.entry = argument("-entry"), o.hasEntry = true;
        else if (a == "-set") o.value = argument("-set"), o.hasSet = true;
        else if (a == "-expand") o.expand = true;
        else if (a == "-keywords") o.keywords = true;
        else if (a == "-value") {}
        else if (a.size() > 1 && a[0] == '-') throw Error("spheruleDict: unknown option '" + a + "' (see -help)");
        else positional.push_back(a);
    }
    if (o.help) return o;
    if (positional.size() != 1) throw Error("spheruleDict: expected one FILE (see -help)");
    o.file = positional[0];
    if (o.hasSet && !o.hasEntry) throw Error("spheruleDict: -set needs -entry (see -help)");
    return o;
}

int run(int argc, char** argv)
{
    const Options o = parseArguments(argc, argv);
    if (o.help) {
        std::cout << usage;
        return 0;
    }
    const fs::path given(o.file);
    const fs::path file = (!o.caseDir.empty() && given.is_relative()) ? fs::path(o.caseDir) / given : given;
    const std::string& display = o.file;  // errors name the file as the user typed it

    if (o.hasSet) {
        DictionaryEditor editor(file, display);
        editor.set(o.entry, o.value);
        editor.write();
        return 0;
    }

    const Dictionary dict = Dictionary::read(file, display);
    const Dictionary* target = &dict;
    if (o.hasEntry) {
        const EntryLookup found = findEntry(dict, o.entry);
        if (!found.parent) throw Error(dict.where(), o.entry, "no such entry");
        if (found.parent->isDict(found.key)) {
            target = &found.parent->subDict(found.key);
        } else {
            if (o.keywords) throw found.parent->error(found.key, "not a sub-dictionary: it has no keywords");
            std::cout << found.parent->valueString(found.key) << '\n';
            return 0;
        }
    }
    if (o.keywords) {
        for (const std::string& k : target->keys()) std::cout << k << '\n';
        return 0;
    }
    std::cout << target->expanded();
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    try {
        return run(argc, argv);
    } catch (const spherule::Error& e) {
        std::cerr << e.what() << '\n';
    } catch (const std::exception& e) {
        std::cerr << "spheruleDict: " << e.what() << '\n';
    }
    return 1;
}
