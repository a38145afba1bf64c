#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "core/Error.hpp"
#include "io/DatWriter.hpp"
#include "ScratchDir.hpp"

namespace spherule {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

std::string readText(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(DatWriter, WritesHeaderAndAlignedRows)
{
    ScratchDir dir;
    const fs::path file = dir / "postProcessing" / "energy" / "0" / "energy.dat";
    DatWriter dat(file, {"kineticEnergy", "mass"});
    EXPECT_EQ(dat.file(), file);
    dat.write(0, {1.0 / 3.0, 2});
    dat.write(0.0125, {-1.5e-300, 12345678901.0});
    // Every row is on disk as soon as write() returns (a killed run keeps it).
    EXPECT_EQ(readText(file),
              "# Time              kineticEnergy     mass\n"
              "0                   0.3333333333      2\n"
              "0.0125              -1.5e-300         1.23456789e+10\n");
}

TEST(DatWriter, TimeHasTwelveAndValuesTenSignificantDigits)
{
    ScratchDir dir;
    DatWriter dat(dir / "a.dat", {"x"});
    dat.write(0.1 + 0.2, {0.1 + 0.2});
    EXPECT_EQ(readText(dir / "a.dat"), "# Time              x\n0.3                 0.3\n");
    dat.write(1.23456789012345, {1.23456789012345});
    EXPECT_NE(readText(dir / "a.dat").find("1.23456789012       1.23456789\n"), std::string::npos);
}

TEST(DatWriter, LongColumnNamesWidenTheirColumn)
{
    ScratchDir dir;
    DatWriter dat(dir / "a.dat", {"aVeryLongColumnNameIndeed", "b"});
    dat.write(1, {2, 3});
    EXPECT_EQ(readText(dir / "a.dat"),
              "# Time              aVeryLongColumnNameIndeed b\n"
              "1                   2                         3\n");
}

TEST(DatWriter, ExistingFileIsKeptAndANewNameUsed)
{
    ScratchDir dir;
    const fs::path file = dir / "probes" / "0.5" / "probes.dat";
    fs::create_directories(file.parent_path());
    std::ofstream(file) << "earlier run\n";
    DatWriter second(file, {"T"});
    EXPECT_EQ(second.file(), dir / "probes" / "0.5" / "probes_0.5.dat");
    DatWriter third(file, {"T"});
    EXPECT_EQ(third.file(), dir / "probes" / "0.5" / "probes_0.5_2.dat");
    second.write(0.5, {300});
    EXPECT_EQ(readText(file), "earlier run\n");
    EXPECT_EQ(readText(second.file()), "# Time              T\n0.5                 300\n");
}

TEST(DatWriter, WrongNumberOfValuesThrows)
{
    ScratchDir dir;
    DatWriter dat(dir / "a.dat", {"x", "y"});
    EXPECT_THROW(dat.write(0, {1}), Error);
}

TEST(DatWriter, ColumnNamesMustBeSingleWords)
{
    ScratchDir dir;
    EXPECT_THROW(DatWriter(dir / "a.dat", {"x", "two words"}), Error);
    EXPECT_THROW(DatWriter(dir / "b.dat", {""}), Error);
    EXPECT_FALSE(fs::exists(dir / "a.dat"));
}

TEST(DatWriter, UncreatableFileThrowsNamingIt)
{
    ScratchDir dir;
    std::ofstream(dir / "file") << "x";
    try {
        DatWriter dat(dir / "file" / "0" / "a.dat", {"x"});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find((dir / "file" / "0" / "a.dat").string()), std::string::npos);
    }
}

TEST(DatWriter, NumpyReadsTheTable)
{
    ScratchDir dir;
    DatWriter dat(dir / "a.dat", {"x", "y"});
    for (int i = 0; i < 5; ++i) dat.write(0.1 * i, {i * 1.5, -i * 1e-20});
    const std::string command =
        "/usr/bin/python3 -c \"import numpy as np, sys; d = np.loadtxt(sys.argv[1]); "
        "assert d.shape == (5, 3) and d[4, 1] == 6.0 and d[4, 2] == -4e-20, d\" " +
        (dir / "a.dat").string();
    EXPECT_EQ(std::system(command.c_str()), 0);
}

}  // namespace
}  // namespace spherule
