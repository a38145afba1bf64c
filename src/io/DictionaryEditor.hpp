#pragma once
// In-place editing of one dictionary file (`spheruleDict FILE -entry a.b -set VALUE`,
// CASES.md): the original bytes are kept; an entry's value span is replaced, or a missing
// entry (and missing sub-dictionaries) is appended at the end of the innermost existing
// parent dictionary. Only entries written in the file itself can be edited: one brought in
// by #include or by a $macro is reported as not editable here.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/Dictionary.hpp"

namespace spherule {

// "a.b.c" or "a/b/c" (foamDictionary's spelling) -> {"a", "b", "c"}; throws on empty parts.
std::vector<std::string> splitEntryPath(const std::string& entryPath);

// The dictionary holding the entry `entryPath` names, and the entry's key there; parent is
// null when there is no such entry. A key that itself contains dots is tried whole first.
struct EntryLookup {
    const Dictionary* parent = nullptr;
    std::string key;
};
EntryLookup findEntry(const Dictionary& dict, const std::string& entryPath);

class DictionaryEditor {
public:
    // Reads `file`; `displayName` names it in errors (default: the path as given).
    explicit DictionaryEditor(const std::filesystem::path& file, const std::string& displayName = {});
    // Edits `text` as if read from `file` (includes are relative to its directory).
    DictionaryEditor(std::string text, const std::filesystem::path& file, const std::string& displayName);

    const std::string& text() const { return text_; }
    const Dictionary& dictionary() const { return dict_; }  // the parse of text()

    struct Span {
        std::size_t begin = 0;
        std::size_t end = 0;  // one past the last byte
    };
    // The bytes of the entry's value (`{ ... }` for a sub-dictionary); nullopt if there is
    // no such entry; throws if it is not written in this file.
    std::optional<Span> valueSpan(const std::string& entryPath) const;

    // Replaces the entry's value by `valueText`, or creates the entry. The edited text must
    // parse; if it does not, nothing changes and the error is thrown.
    void set(const std::string& entryPath, const std::string& valueText);

    // Writes text() back to the file: to a temporary beside it, then renamed over it.
    void write() const;

private:
    std::filesystem::path file_;
    std::string display_;
    std::string text_;
    Dictionary dict_;
};

}  // namespace spherule
