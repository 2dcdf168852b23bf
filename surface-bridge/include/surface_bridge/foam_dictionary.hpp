// An OpenFOAM file read as OpenFOAM reads it: its FoamFile header and its
// entries, `keyword value;` or `keyword { ... }`, with
//   - #include "file" and #includeIfPresent "file" (relative to the including
//     file, environment variables such as $PBF_ROOT expanded),
//   - $name in a value: the tokens of the entry `name` of this dictionary or
//     the nearest enclosing one that has it,
//   - a repeated keyword replacing the earlier entry, and a repeated
//     sub-dictionary merging into it (OpenFOAM's default),
//   - "quoted" keywords as regular expressions: find() takes an entry of
//     the keyword itself first, then the last pattern that matches it,
//   - the header's `format binary` (and `arch`) for the lists after it.
// Everything else OpenFOAM can evaluate (#calc, #eval, #codeStream, #ifeq,
// scoped $a/b) is refused with an InputError naming the file and line,
// never read approximately.
#pragma once

#include "surface_bridge/foam_tokens.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace surface_bridge {

struct FoamEntry;

struct FoamDictionary
{
    std::vector<FoamEntry> entries;   // in the order of the file
    SourcePosition position;          // where it starts

    // The entry named keyword, else the last pattern entry that matches it.
    const FoamEntry* find(const std::string& keyword) const;
    // The entry, or an InputError naming this dictionary's place and `meaning`.
    const FoamEntry& require(const std::string& keyword, const std::string& meaning) const;
};

struct FoamEntry
{
    std::string keyword;
    bool isPattern = false;   // the keyword was quoted: a regular expression
    SourcePosition position;
    std::vector<FoamToken> value;               // a primitive entry, without its ';'
    std::optional<FoamDictionary> dictionary;   // or a sub-dictionary

    // The value's tokens as OpenFOAM writes them, separated by spaces.
    std::string valueText() const;
};

struct FoamFile
{
    std::filesystem::path path;
    FoamDictionary header;   // FoamFile { ... } (empty if the file has none)
    FoamDictionary body;     // every other entry
};

FoamFile readFoamFile(const std::filesystem::path& file);

} // namespace surface_bridge
