// The tokens of OpenFOAM's file grammar (as OpenFOAM's own ISstream reads
// them): words, "strings", numbers, $variables, punctuation, with // and
// /* */ comments skipped and every token tagged with its file and line.
// A `List<scalar>` compound (ascii `N (...)` or `N {v}`, or binary) becomes
// one token holding its values; so does a binary List<vector> (or any list
// of scalar components), and a binary List<label>, List<bool> one holding
// its bytes.
#pragma once

#include "surface_bridge/error.hpp"

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace surface_bridge {

struct SourcePosition
{
    std::shared_ptr<const std::filesystem::path> file;
    int line = 0;

    std::string describe() const;   // "file:line"
};

// An InputError "file:line: problem".
InputError syntaxError(const SourcePosition& position, const std::string& problem);

struct FoamToken
{
    enum class Kind { word, string, number, variable, punctuation, scalarList, binaryList };

    Kind kind;
    // word; string contents; number as written; variable name without '$';
    // punctuation character; element type (scalar, vector) of a list.
    std::string text;
    std::vector<double> scalars;   // scalarList: every component of every element
    std::string bytes;             // binaryList: the raw block
    std::size_t count = 0;         // scalarList, binaryList: number of elements
    SourcePosition position;

    bool isPunctuation(char c) const { return kind == Kind::punctuation && text.size() == 1 && text[0] == c; }
    // The token as OpenFOAM would write it in ascii (lists at full precision).
    std::string canonical() const;
};

// How a binary file stores its numbers: the FoamFile header's `arch`.
struct BinaryLayout
{
    int labelBytes = 4;
    int scalarBytes = 8;
};

class FoamTokenizer
{
public:
    // Reads the whole file; throws InputError if it cannot be read or is
    // compressed.
    explicit FoamTokenizer(const std::filesystem::path& file);

    // The next token, or nothing at the end of the file.
    std::optional<FoamToken> next();

    // From here on, lists are binary blocks (the header said format binary).
    void readListsAsBinary(BinaryLayout layout);

    SourcePosition position() const { return {file_, line_}; }

private:
    bool skipWhitespaceAndComments();
    FoamToken readString();
    FoamToken readNumber();
    FoamToken readWord();
    FoamToken readVariable();
    void readCompound(FoamToken& token);
    void readBinaryBlock(FoamToken& token, std::size_t elementBytes);
    std::size_t readCount(const FoamToken& listType);
    FoamToken expectToken(const std::string& what);

    std::shared_ptr<const std::filesystem::path> file_;
    std::string text_;
    std::size_t at_ = 0;
    int line_ = 1;
    std::optional<BinaryLayout> binary_;
};

} // namespace surface_bridge
