#include "surface_bridge/error.hpp"
#include "surface_bridge/foam_dictionary.hpp"

#include "temporary_directory.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace surface_bridge;
namespace fs = std::filesystem;

namespace {

const std::string header = "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
                           "    object test;\n}\n";   // 7 lines

fs::path writeText(const fs::path& file, const std::string& text)
{
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file;
}

std::string value(const FoamDictionary& dictionary, const std::string& keyword)
{
    const FoamEntry* entry = dictionary.find(keyword);
    return entry ? entry->valueText() : "<missing " + keyword + ">";
}

// The error of reading `file`, which must name `where` (file:line) and `what`.
void expectRefused(const fs::path& file, int line, const std::string& what)
{
    try
    {
        readFoamFile(file);
        ADD_FAILURE() << file << " was read, expected an error at line " << line << " about " << what;
    }
    catch (const InputError& error)
    {
        const std::string message = error.what();
        EXPECT_NE(message.find(file.string() + ":" + std::to_string(line) + ": "), std::string::npos) << message;
        EXPECT_NE(message.find(what), std::string::npos) << message;
    }
}

} // namespace

TEST(FoamDictionary, CommentsThatHoldKeywordsAndBracesAreSkipped)
{
    TemporaryDirectory dir;
    const fs::path file = writeText(dir.path() / "summary",
        header + "// cellSize 1; {\n/* bounds (9 9 9 9 9 9);\n   cellSize 2; } */\n"
                 "cellSize 5e-06; // cellSize 3;\n"
                 "note \"// not a comment; cellSize 4;\";\n"
                 "bounds (0 3e-4 /* inner */ 0 1.5e-4 -2e-05 1e-4);\n");
    const FoamFile read = readFoamFile(file);
    EXPECT_EQ(value(read.body, "cellSize"), "5e-06");
    EXPECT_EQ(value(read.body, "bounds"), "( 0 3e-4 0 1.5e-4 -2e-05 1e-4 )");
    EXPECT_EQ(read.body.find("note")->value.at(0).text, "// not a comment; cellSize 4;");
    EXPECT_EQ(read.body.entries.size(), 3u);
    EXPECT_EQ(value(read.header, "object"), "test");
}

TEST(FoamDictionary, SubDictionariesKeepTheirEntries)
{
    TemporaryDirectory dir;
    // Several entries on a line, a sub-dictionary that opens on the line of
    // its keyword and closes on the line of an entry, nested twice.
    const fs::path file = writeText(dir.path() / "dict",
        header + "a 1; outer { a 2; inner { a 3; b (1 2\n 3); } c 4; }\nd 5;\n");
    const FoamDictionary body = readFoamFile(file).body;
    EXPECT_EQ(value(body, "a"), "1");
    EXPECT_EQ(value(body, "d"), "5");
    const FoamDictionary& outer = *body.find("outer")->dictionary;
    EXPECT_EQ(value(outer, "a"), "2");
    EXPECT_EQ(value(outer, "c"), "4");
    EXPECT_EQ(value(*outer.find("inner")->dictionary, "a"), "3");
    EXPECT_EQ(value(*outer.find("inner")->dictionary, "b"), "( 1 2 3 )");
    EXPECT_EQ(body.find("d")->position.line, 10);
}

TEST(FoamDictionary, RepeatedEntriesReplaceAndSubDictionariesMerge)
{
    TemporaryDirectory dir;
    const fs::path file = writeText(dir.path() / "dict",
        header + "a 1;\nlaser { power 360; speed 0.6; }\na 2;\nlaser { power 60; }\n");
    const FoamDictionary body = readFoamFile(file).body;
    EXPECT_EQ(value(body, "a"), "2");
    EXPECT_EQ(value(*body.find("laser")->dictionary, "power"), "60");
    EXPECT_EQ(value(*body.find("laser")->dictionary, "speed"), "0.6");
    EXPECT_EQ(body.entries.size(), 2u);
}

TEST(FoamDictionary, IncludesAreRelativeToTheIncludingFile)
{
    TemporaryDirectory dir;
    writeText(dir.path() / "materials" / "metal", header + "rho 4500; // the included file's own header is dropped\n");
    writeText(dir.path() / "materials" / "common", "#include \"metal\"\nCp 600;\n");
    writeText(dir.path() / "case" / "constant" / "gas", "rho 1.6;\n");
    ::setenv("SURFACE_BRIDGE_TEST_ROOT", dir.path().c_str(), 1);
    const fs::path file = writeText(dir.path() / "case" / "constant" / "transportProperties",
        header + "metal { #include \"../../materials/common\" }\n"
                 "gas { #include \"$SURFACE_BRIDGE_TEST_ROOT/case/constant/gas\" }\n"
                 "#includeIfPresent \"absent\"\n"
                 "sigma 0;\n");
    const FoamDictionary body = readFoamFile(file).body;
    const FoamDictionary& metal = *body.find("metal")->dictionary;
    EXPECT_EQ(value(metal, "rho"), "4500");
    EXPECT_EQ(value(metal, "Cp"), "600");
    EXPECT_EQ(metal.find("FoamFile"), nullptr);
    EXPECT_EQ(value(*body.find("gas")->dictionary, "rho"), "1.6");
    EXPECT_EQ(value(body, "sigma"), "0");
    // An error in an included file names that file and its line.
    writeText(dir.path() / "materials" / "common", "Cp 600\n#include \"metal\"\n");
    expectRefused(dir.path() / "materials" / "common", 2, "';' missing");
    try
    {
        readFoamFile(file);
        ADD_FAILURE() << "an included file without a ';' was read";
    }
    catch (const InputError& error)
    {
        EXPECT_NE(std::string(error.what()).find((dir.path() / "materials" / "common").string() + ":2: "),
                  std::string::npos) << error.what();
    }
    const fs::path missing = writeText(dir.path() / "missing", header + "\n#include \"nowhere\"\n");
    expectRefused(missing, 9, "there is no file");
    const fs::path unset = writeText(dir.path() / "unset", header + "#include \"$SURFACE_BRIDGE_UNSET_VARIABLE/x\"\n");
    expectRefused(unset, 8, "SURFACE_BRIDGE_UNSET_VARIABLE");
    const fs::path loop = writeText(dir.path() / "loop", "#include \"loop\"\n");
    expectRefused(loop, 1, "includes itself");
}

TEST(FoamDictionary, VariablesTakeTheValueOfAnEnclosingEntry)
{
    TemporaryDirectory dir;
    const fs::path file = writeText(dir.path() / "dict",
        header + "Thot 311;\nG 2e3;\nhot { value uniform $Thot; g ${G}; Thot 400; again $Thot; }\n"
                 "list ($Thot $G);\n");
    const FoamDictionary body = readFoamFile(file).body;
    const FoamDictionary& hot = *body.find("hot")->dictionary;
    EXPECT_EQ(value(hot, "value"), "uniform 311");
    EXPECT_EQ(value(hot, "g"), "2e3");
    EXPECT_EQ(value(hot, "again"), "400");   // the nearest scope that has it
    EXPECT_EQ(value(body, "list"), "( 311 2e3 )");

    expectRefused(writeText(dir.path() / "unknown", header + "a 1;\nb $c;\n"), 9, "no entry c");
    expectRefused(writeText(dir.path() / "later", header + "b $c;\nc 1;\n"), 8, "no entry c");
    expectRefused(writeText(dir.path() / "scoped", header + "a { b 1; }\nc $a/b;\n"), 9, "scoped variable");
    expectRefused(writeText(dir.path() / "top", header + "a 1;\nc $:a;\n"), 9, "scoped variable");
    expectRefused(writeText(dir.path() / "dictionary", header + "a { b 1; }\nc $a;\n"), 9, "sub-dictionary");
    expectRefused(writeText(dir.path() / "entry", header + "a { b 1; }\nc { $a; }\n"), 9, "in place of an entry");
}

TEST(FoamDictionary, WhatItDoesNotEvaluateIsRefusedWithItsLine)
{
    TemporaryDirectory dir;
    expectRefused(writeText(dir.path() / "calc", header + "a 1;\nb #calc \"$a*2\";\n"), 9, "#calc");
    expectRefused(writeText(dir.path() / "eval", header + "\ng uniform #eval{ -$G };\n"), 9, "#eval");
    expectRefused(writeText(dir.path() / "remove", header + "#remove a\n"), 8, "#remove");
    expectRefused(writeText(dir.path() / "code", header + "a #codeStream\n{\n code #{ os << 1; #};\n};\n"), 8,
                  "#codeStream");
    expectRefused(writeText(dir.path() / "regex", header + "\"(yMin|yMax\" { type cyclic; }\n"), 8,
                  "not a valid regular expression");
}

TEST(FoamDictionary, MalformedInputNamesTheLine)
{
    TemporaryDirectory dir;
    expectRefused(writeText(dir.path() / "semicolon", header + "a 1\n}\n"), 8, "has no ';' before the '}' on line 9");
    expectRefused(writeText(dir.path() / "nosemicolon", header + "a 1;\nb 2\n"), 9, "has no ';' before the end");
    expectRefused(writeText(dir.path() / "inner", header + "d\n{\n    a 1\n}\n"), 10, "has no ';' before the '}'");
    expectRefused(writeText(dir.path() / "open", header + "\nd\n{\n    a 1;\n"), 10, "never closed with '}'");
    expectRefused(writeText(dir.path() / "close", header + "a 1;\n}\n"), 9, "closes no dictionary");
    expectRefused(writeText(dir.path() / "comment", header + "a 1;\n/* b 2;\n"), 9, "never closed with */");
    expectRefused(writeText(dir.path() / "string", header + "a \"x;\nb 2;\n"), 8, "never closed");
    expectRefused(writeText(dir.path() / "brackets", header + "a (1 2];\n"), 8, "does not match the '('");
    expectRefused(writeText(dir.path() / "number", header + "a 1.2.3;\n"), 8, "'1.2.3' is not a number");
    expectRefused(writeText(dir.path() / "keyword", header + "(1 2);\n"), 8, "expected a keyword");
    expectRefused(writeText(dir.path() / "count", header + "a List<scalar> 3(1 2);\n"), 8,
                  "says it has 3 elements but holds 2");
    expectRefused(writeText(dir.path() / "element", header + "a List<scalar>\n2\n(\n1\nx\n);\n"), 12,
                  "element 2");
    expectRefused(writeText(dir.path() / "format", "FoamFile { format binay; }\na 1;\n"), 1, "format binay");
    EXPECT_THROW(readFoamFile(writeText(dir.path() / "gzip", "\x1f\x8b\x08")), InputError);
}

TEST(FoamDictionary, ScalarListsAsciiAndUniform)
{
    TemporaryDirectory dir;
    const fs::path file = writeText(dir.path() / "lists",
        header + "a List<scalar> 3(1 -2.5e-3 .5);\nb List<scalar> 4{0.25};\nc List<scalar> 0();\n"
                 "v List<vector> 2((1 2 3) (4 5 6));\n");
    const FoamDictionary body = readFoamFile(file).body;
    EXPECT_EQ(body.find("a")->value.at(0).scalars, (std::vector<double>{1, -2.5e-3, 0.5}));
    EXPECT_EQ(body.find("b")->value.at(0).scalars, std::vector<double>(4, 0.25));
    EXPECT_TRUE(body.find("c")->value.at(0).scalars.empty());
    EXPECT_EQ(body.find("c")->value.at(0).kind, FoamToken::Kind::scalarList);
    EXPECT_EQ(value(body, "v"), "List<vector> 2 ( ( 1 2 3 ) ( 4 5 6 ) )");
    EXPECT_EQ(value(body, "a"), "List<scalar> 3(1 -0.0025 0.5)");
}

TEST(FoamDictionary, QuotedKeywordsArePatternsAfterTheKeywordsThemselves)
{
    TemporaryDirectory dir;
    const fs::path file = writeText(dir.path() / "U",
        header + "boundaryField\n{\n    \".*\" { type noSlip; }\n    \"(yMin|yMax)\" { type cyclic; }\n"
                 "    zMax { type slip; }\n    \"z.*\" { type fixedValue; }\n}\n");
    const FoamFile read = readFoamFile(file);
    const FoamDictionary& patches = *read.body.find("boundaryField")->dictionary;
    auto type = [&](const std::string& patch) { return value(*patches.find(patch)->dictionary, "type"); };
    EXPECT_EQ(type("yMin"), "cyclic");
    EXPECT_EQ(type("zMax"), "slip");         // the keyword itself before any pattern
    EXPECT_EQ(type("zMin"), "fixedValue");   // the last pattern that matches
    EXPECT_EQ(type("xMin"), "noSlip");
    EXPECT_TRUE(patches.entries[0].isPattern);
}
