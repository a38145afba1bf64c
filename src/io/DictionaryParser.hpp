#pragma once
// Private to src/io: the parsed form of a Dictionary, shared by Dictionary.cpp (accessors),
// DictionaryParser.cpp (reading) and DictionaryEditor.cpp (byte spans for in-place edits).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "io/Dictionary.hpp"

namespace spherule {

inline constexpr std::size_t noOffset = static_cast<std::size_t>(-1);

struct DictionaryEntry {
    std::string keyword;
    bool keywordQuoted = false;      // written as "..." (regular-expression keys)
    SourceLocation where;            // the keyword
    std::vector<Token> tokens;       // primitive value, macros expanded, without ';'
    std::optional<Dictionary> dict;  // set for a sub-dictionary entry

    // Provenance, for DictionaryEditor: only entries written in the top-level file itself
    // (fileIndex 0, no macro origin) can be edited in place.
    int fileIndex = 0;
    std::string origin;  // non-empty when copied in by a macro, e.g. "$inlet"
    // Byte span of the value as written in its file: first to last value token, or
    // '{' to '}' inclusive for a sub-dictionary; empty span at the ';' for an empty value.
    std::size_t valueBegin = 0;
    std::size_t valueEnd = 0;
};

struct Dictionary::Impl {
    std::string path;     // dotted path, "" at the top
    SourceLocation where;  // the keyword of the entry holding it; the file (line 1) at the top
    std::vector<DictionaryEntry> entries;  // file order
    std::unordered_map<std::string, std::size_t> index;

    int fileIndex = 0;
    std::string origin;
    std::size_t closeBrace = noOffset;  // offset of the closing '}' (noOffset at the top)

    const DictionaryEntry* find(std::string_view key) const;
    // OpenFOAM's default #inputMode merge: a duplicate sub-dictionary merges into the
    // earlier one, any other duplicate replaces the earlier entry in place.
    void add(DictionaryEntry entry);
};

std::string joinPath(const std::string& parent, const std::string& key);

// Gives `dict` (recursively) a new dotted path, e.g. after a macro copies it elsewhere.
void rebase(Dictionary& dict, const std::string& path);

// Parses `text` into `into`, whose existing entries are visible to macros. `file` is the
// file the text came from (include base and loop detection), empty for in-memory text, in
// which case includes are relative to the directory of `displayName`.
void parseDictionaryText(Dictionary& into, const std::string& text, const std::string& displayName,
                         const std::filesystem::path& file);

// Reads a whole file; throws spherule::Error located at `where` if it cannot.
std::string readFileText(const std::filesystem::path& file, const SourceLocation& where,
                         const std::string& entry);

}  // namespace spherule
