#include "surface_bridge/error.hpp"
#include "surface_bridge/openfoam_case.hpp"
#include "surface_bridge/openfoam_reader.hpp"

#include "temporary_directory.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>

using namespace surface_bridge;
namespace fs = std::filesystem;

namespace {

fs::path writeText(const fs::path& file, const std::string& text)
{
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file;
}

// The header and list as OpenFOAM writes a binary volScalarField.
std::string binaryField(const std::vector<double>& values)
{
    std::string text = "FoamFile\n{\n    version     2.0;\n    format      binary;\n"
                       "    arch        \"LSB;label=32;scalar=64\";\n    class       volScalarField;\n"
                       "    object      alpha.metal;\n}\n\ndimensions      [0 0 0 0 0 0 0];\n\n"
                       "internalField   nonuniform List<scalar> "
                     + std::to_string(values.size()) + "\n(";
    text.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
    return text + ")\n;\n\nboundaryField\n{\n}\n";
}

} // namespace

TEST(OpenFoamReader, ReadsBackWhatTheWriterWrites)
{
    TemporaryDirectory dir;
    const CartesianGrid grid({0, 0, 0}, {3e-5, 2e-5, 1e-5}, 1e-5, {false, true, false});
    const std::vector<double> values{0.0, 1.0, 0.25, 1.0 / 3.0, 1e-300, 0.999999999999};
    const OpenFoamCaseWriter writer(dir.path(), "case", grid);
    writer.writeField("alpha.metal", "[0 0 0 0 0 0 0]", values);
    writer.writeUniformField("T", "[0 0 0 1 0 0 0]", 298.5);
    EXPECT_EQ(readScalarInternalField(dir.path() / "0" / "alpha.metal", 6), values);
    EXPECT_EQ(readScalarInternalField(dir.path() / "0" / "T", 6), std::vector<double>(6, 298.5));
    EXPECT_THROW(readScalarInternalField(dir.path() / "0" / "alpha.metal", 7), InputError);
}

TEST(OpenFoamReader, ReadsBinaryFields)
{
    TemporaryDirectory dir;
    const std::vector<double> values{0.0, 1.0, 0.5, 41.0 / 3.0};
    writeText(dir.path() / "1e-3" / "alpha.metal", binaryField(values));
    EXPECT_EQ(readScalarInternalField(dir.path() / "1e-3" / "alpha.metal", 4), values);

    std::string truncated = binaryField(values);
    truncated.resize(truncated.find('(') + 10);
    writeText(dir.path() / "2e-3" / "alpha.metal", truncated);
    EXPECT_THROW(readScalarInternalField(dir.path() / "2e-3" / "alpha.metal", 4), InputError);

    writeText(dir.path() / "3e-3" / "alpha.metal",
              binaryField({0.0, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0}));
    EXPECT_THROW(readScalarInternalField(dir.path() / "3e-3" / "alpha.metal", 4), InputError);
}

TEST(OpenFoamReader, LatestTimeIsTheLargestNumericDirectory)
{
    TemporaryDirectory dir;
    EXPECT_THROW(latestTimeDirectory(dir.path()), InputError);
    for (const char* name : {"0", "5e-4", "0.0015", "constant", "system", "1e-3"})
        fs::create_directories(dir.path() / name);
    EXPECT_EQ(latestTimeDirectory(dir.path()).filename(), "0.0015");
}

TEST(OpenFoamReader, TimeByNameValueOrLatest)
{
    TemporaryDirectory dir;
    for (const char* name : {"0", "5e-4", "0.0015", "constant", "1e-3"})
        fs::create_directories(dir.path() / name);
    EXPECT_EQ(timeDirectory(dir.path(), "latest").filename(), "0.0015");
    EXPECT_EQ(timeDirectory(dir.path(), "5e-4").filename(), "5e-4");
    EXPECT_EQ(timeDirectory(dir.path(), "0.001").filename(), "1e-3");   // by value
    try
    {
        timeDirectory(dir.path(), "0.002");
        FAIL() << "no error for a missing time";
    }
    catch (const InputError& error)
    {
        EXPECT_NE(std::string(error.what()).find("its times: 0 5e-4 1e-3 0.0015"), std::string::npos)
            << error.what();
    }
    // A time only in the processor directories of a decomposed case.
    fs::create_directories(dir.path() / "processor0" / "0.002");
    for (const char* time : {"latest", "0.002"})
    {
        try
        {
            timeDirectory(dir.path(), time);
            FAIL() << "no error for a time that needs reconstructPar";
        }
        catch (const InputError& error)
        {
            EXPECT_NE(std::string(error.what()).find("reconstructPar"), std::string::npos) << error.what();
        }
    }
}

TEST(OpenFoamReader, GridOfAVoxelisedCase)
{
    TemporaryDirectory dir;
    EXPECT_THROW(readVoxelisedGrid(dir.path()), InputError);
    writeText(dir.path() / "constant" / "voxeliseSummary",
              "FoamFile\n{\n    object voxeliseSummary;\n}\nbounds (0 3e-4 0 1.5e-4 -2e-05 1e-4);\ncellSize 5e-06;\n");
    const VoxelisedGrid grid = readVoxelisedGrid(dir.path());
    EXPECT_EQ(grid.bounds, (std::vector<double>{0, 3e-4, 0, 1.5e-4, -2e-05, 1e-4}));
    EXPECT_EQ(grid.cellSize, 5e-06);
    writeText(dir.path() / "constant" / "voxeliseSummary", "bounds (0 3e-4 0 1.5e-4);\ncellSize 5e-06;\n");
    EXPECT_THROW(readVoxelisedGrid(dir.path()), InputError);
    // Hand-edited: the entries in comments and a sub-dictionary are not the grid's.
    writeText(dir.path() / "constant" / "voxeliseSummary",
              "FoamFile { object voxeliseSummary; }\n// bounds (0 1 0 1 0 1); {\nnote { cellSize 1; }\n"
              "/* cellSize 2;\n} */ bounds (0 3e-4 0 1.5e-4 -2e-05 1e-4);\ncellSize 5e-06; // was 1e-05\n");
    const VoxelisedGrid edited = readVoxelisedGrid(dir.path());
    EXPECT_EQ(edited.bounds, (std::vector<double>{0, 3e-4, 0, 1.5e-4, -2e-05, 1e-4}));
    EXPECT_EQ(edited.cellSize, 5e-06);
    EXPECT_FALSE(edited.grid({false, true, false}).graded());
    // A graded grid's z nodes; a list that does not span the bounds is refused.
    writeText(dir.path() / "constant" / "voxeliseSummary",
              "bounds (0 3e-4 0 1.5e-4 -2e-05 1e-4);\ncellSize 5e-06;\nzNodes (-2e-05 -5e-06 0 5e-06 1e-05 1e-4);\n");
    const CartesianGrid graded = readVoxelisedGrid(dir.path()).grid({false, true, false});
    EXPECT_TRUE(graded.graded());
    EXPECT_EQ(graded.cells(2), 5);
    EXPECT_DOUBLE_EQ(graded.width(2, 4), 9e-5);
    EXPECT_DOUBLE_EQ(graded.cellVolume(0), 5e-06 * 5e-06 * 1.5e-05);
    writeText(dir.path() / "constant" / "voxeliseSummary",
              "bounds (0 3e-4 0 1.5e-4 -2e-05 1e-4);\ncellSize 5e-06;\nzNodes (-2e-05 0 5e-05);\n");
    EXPECT_THROW(readVoxelisedGrid(dir.path()).grid({false, true, false}), InputError);
}

TEST(OpenFoamReader, AFieldWithMisleadingCommentsIsReadCorrectly)
{
    TemporaryDirectory dir;
    writeText(dir.path() / "T",
              "FoamFile\n{\n    format ascii;\n    class volScalarField;\n    object T; // internalField uniform 6;\n}\n"
              "// internalField uniform 7;\n/* internalField nonuniform List<scalar> 3(9 9 9);\n*/\n"
              "dimensions [0 0 0 1 0 0 0];\n"
              "internalField   nonuniform List<scalar> 3 // internalField uniform 8;\n(\n298 /* 1000 */ 300.5\n301\n);\n"
              "boundaryField\n{\n    // internalField uniform 9;\n    zMin { type fixedValue; value uniform 298; }\n"
              "    yMin { type cyclic; }\n}\n");
    EXPECT_EQ(readScalarInternalField(dir.path() / "T", 3), (std::vector<double>{298, 300.5, 301}));
}

TEST(OpenFoamReader, BinaryFieldWithEveryKindOfPatch)
{
    // The patches of the fields meltPoolFoam writes for the studies, in the
    // layout OpenFOAM's binary writer uses (Field::writeEntry, writeList):
    // a list of size 0 is its size alone, any other "N\n(" bytes ")".
    auto list = [](const std::string& type, const std::vector<double>& values) {
        const std::size_t components = type == "vector" ? 3 : 1;
        std::string text = "nonuniform List<" + type + "> \n" + std::to_string(values.size() / components) + "\n";
        if (!values.empty())
            text += "(" + std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double))
                  + ")";
        return text;
    };
    // 10/3 holds a '\n' byte, 1 + 40 and 41 ulp a '(' and a ')' byte.
    const double ulp = std::numeric_limits<double>::epsilon();
    const std::vector<double> cells{0.0, 1.0 + 40 * ulp, 1e-300, 1.0 + 41 * ulp, 10.0 / 3.0, 41.0};
    const std::string text =
        "FoamFile\n{\n    version 2.0;\n    format binary;\n    arch \"LSB;label=32;scalar=64\";\n"
        "    class volScalarField;\n    location \"0.001\";\n    object liquidFraction;\n}\n"
        "dimensions [0 0 0 0 0 0 0];\n\ninternalField   " + list("scalar", cells) + ";\n\n"
        "boundaryField\n{\n"
        "    xMin { type calculated; value " + list("scalar", {0.25, 0.75}) + "; }\n"
        "    xMax { type zeroGradient; }\n"
        "    yMin { type cyclic; }\n    yMax { type cyclic; }\n"
        "    zMin { type fixedValue; value uniform 298; }\n"
        "    zMax { type inletOutlet; inletValue uniform 0; value " + list("scalar", {}) + "; }\n"
        "    lid { type fixedFluxPressure; gradient " + list("scalar", {1.0, 2.0}) + "; value uniform 0; }\n"
        "    wall { type noSlip; velocity " + list("vector", {1, 2, 3, 4, 5, 6}) + "; }\n"
        "}\n";
    TemporaryDirectory dir;
    writeText(dir.path() / "liquidFraction", text);
    EXPECT_EQ(readScalarInternalField(dir.path() / "liquidFraction", cells.size()), cells);

    // The same field with a patch cut off, and with a list one value short.
    writeText(dir.path() / "cut", text.substr(0, text.find("zMin")));
    EXPECT_THROW(readScalarInternalField(dir.path() / "cut", cells.size()), InputError);
    std::string shortList = text;
    shortList.replace(shortList.find("\n6\n"), 3, "\n5\n");
    writeText(dir.path() / "short", shortList);
    try
    {
        readScalarInternalField(dir.path() / "short", cells.size());
        FAIL() << "a binary list with a wrong size was read";
    }
    catch (const InputError& error)
    {
        EXPECT_NE(std::string(error.what()).find((dir.path() / "short").string() + ":13: "), std::string::npos)
            << error.what();
    }
}

TEST(OpenFoamReader, FieldsThatAreNotOneValuePerCellAreRefused)
{
    TemporaryDirectory dir;
    const std::string head = "FoamFile { format ascii; class volScalarField; object T; }\n";
    const std::string patches = "boundaryField { zMin { type zeroGradient; } }\n";
    auto refused = [&](const std::string& name, const std::string& body, const std::string& what) {
        writeText(dir.path() / name, head + body);
        try
        {
            readScalarInternalField(dir.path() / name, 3);
            ADD_FAILURE() << name << " was read";
        }
        catch (const InputError& error)
        {
            EXPECT_NE(std::string(error.what()).find((dir.path() / name).string() + ":"), std::string::npos)
                << error.what();
            EXPECT_NE(std::string(error.what()).find(what), std::string::npos) << error.what();
        }
    };
    refused("vector", "internalField uniform (0 0 0);\n" + patches, "must be `uniform <value>`");
    refused("size", "internalField nonuniform List<scalar> 2(1 2);\n" + patches, "has 2 values but the mesh has 3");
    refused("missing", "dimensions [0 0 0 1 0 0 0];\n" + patches, "no entry internalField");
    refused("patches", "internalField uniform 1;\n", "no entry boundaryField");
    refused("patch", "internalField uniform 1;\nboundaryField { zMin zeroGradient; }\n", "must be a dictionary");
    refused("type", "internalField uniform 1;\nboundaryField { zMin { value uniform 1; } }\n", "no entry type");
    writeText(dir.path() / "U", "FoamFile { format ascii; class volVectorField; object U; }\n"
                                "internalField uniform (0 0 0);\n" + patches);
    EXPECT_THROW(readScalarInternalField(dir.path() / "U", 3), InputError);
    EXPECT_EQ(readScalarInternalField(writeText(dir.path() / "uniform", head + "internalField uniform 2.5;\n" + patches),
                                      3),
              std::vector<double>(3, 2.5));
}
