#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "core/Error.hpp"
#include "io/VtkIO.hpp"
#include "io/WriteFailure.hpp"
#include "ScratchDir.hpp"

namespace spherule {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

// Values chosen to break any decimal or single-precision detour.
std::vector<double> awkwardDoubles()
{
    return {0.1,
            1.0 / 3.0,
            -0.0,
            0.0,
            1e308,
            -1e308,
            std::numeric_limits<double>::max(),
            std::numeric_limits<double>::lowest(),
            std::numeric_limits<double>::min(),
            std::numeric_limits<double>::denorm_min(),
            4.9406564584124654e-320,  // a denormal above the minimum
            std::nextafter(1.0, 2.0),
            -2.2250738585072009e-308,
            6.02214076e23,
            300.15};
}

PointArray realArray(std::string name, int components, std::size_t n, std::mt19937_64& random)
{
    PointArray array{std::move(name), components, false, {}, {}};
    const std::vector<double> awkward = awkwardDoubles();
    std::uniform_real_distribution<double> uniform(-1e3, 1e3);
    for (std::size_t i = 0; i < n * static_cast<std::size_t>(components); ++i)
        array.real.push_back(i < awkward.size() ? awkward[i] : uniform(random));
    return array;
}

PointArray intArray(std::string name, int components, std::size_t n, std::mt19937_64& random)
{
    PointArray array{std::move(name), components, true, {}, {}};
    const std::vector<std::int64_t> awkward = {0, -1, 1, std::numeric_limits<std::int64_t>::max(),
                                               std::numeric_limits<std::int64_t>::min(), 1LL << 53};
    for (std::size_t i = 0; i < n * static_cast<std::size_t>(components); ++i)
        array.ints.push_back(i < awkward.size() ? awkward[i] : static_cast<std::int64_t>(random()));
    return array;
}

PointTable sampleTable(std::size_t n, std::uint64_t seed = 7)
{
    std::mt19937_64 random(seed);
    PointTable table;
    const std::vector<double> awkward = awkwardDoubles();
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (std::size_t i = 0; i < 3 * n; ++i) table.points.push_back(i < awkward.size() ? awkward[i] : uniform(random));

    PointArray id{"id", 1, true, {}, {}};
    for (std::size_t i = 0; i < n; ++i) id.ints.push_back(static_cast<std::int64_t>(n - i) * 1000003);
    table.arrays.push_back(std::move(id));
    table.arrays.push_back(intArray("phase", 1, n, random));
    table.arrays.push_back(intArray("cellIndex", 3, n, random));
    table.arrays.push_back(realArray("T", 1, n, random));
    table.arrays.push_back(realArray("U", 3, n, random));
    table.fieldData = {{"time", 0.1}, {"timeIndex", 42}, {"deltaT", 1.0 / 3.0}, {"deltaT0", 2.5e-7},
                       {"tiny", std::numeric_limits<double>::denorm_min()}};
    return table;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

void expectBitExact(const PointTable& expected, const PointTable& actual)
{
    EXPECT_TRUE(sameBits(expected.points, actual.points)) << "points differ";
    ASSERT_EQ(expected.arrays.size(), actual.arrays.size());
    for (std::size_t a = 0; a < expected.arrays.size(); ++a) {
        const PointArray& e = expected.arrays[a];
        const PointArray& r = actual.arrays[a];
        EXPECT_EQ(e.name, r.name);
        EXPECT_EQ(e.components, r.components) << e.name;
        EXPECT_EQ(e.integer, r.integer) << e.name;
        EXPECT_EQ(e.ints, r.ints) << e.name;
        EXPECT_TRUE(sameBits(e.real, r.real)) << e.name << " differs";
    }
    ASSERT_EQ(expected.fieldData.size(), actual.fieldData.size());
    for (const auto& [name, value] : expected.fieldData) {
        const double* read = actual.findFieldData(name);
        ASSERT_NE(read, nullptr) << name;
        EXPECT_EQ(std::memcmp(read, &value, sizeof value), 0) << name;
    }
}

std::string readText(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<std::string> directoryEntries(const fs::path& dir)
{
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(PointTable, FindsArraysAndFieldDataByName)
{
    const PointTable table = sampleTable(4);
    ASSERT_NE(table.find("U"), nullptr);
    EXPECT_EQ(table.find("U")->components, 3);
    EXPECT_EQ(table.find("nonexistent"), nullptr);
    ASSERT_NE(table.findFieldData("timeIndex"), nullptr);
    EXPECT_EQ(*table.findFieldData("timeIndex"), 42.0);
    EXPECT_EQ(table.findFieldData("nonexistent"), nullptr);
}

TEST(Vtu, BinaryRoundTripIsBitExact)
{
    ScratchDir dir;
    const PointTable table = sampleTable(1000);
    writeVtu(table, dir / "particles.vtu");
    expectBitExact(table, readVtu(dir / "particles.vtu"));
}

// Restart from the raw appended files Spherule 0.1 wrote.
TEST(Vtu, RawAppendedRoundTripIsBitExact)
{
    ScratchDir dir;
    const PointTable table = sampleTable(1000);
    writeVtu(table, dir / "particles.vtu", VtuEncoding::appendedRaw);
    expectBitExact(table, readVtu(dir / "particles.vtu"));
}

TEST(Vtu, BinaryRoundTripKeepsNonFiniteValues)
{
    ScratchDir dir;
    PointTable table;
    table.points = {0, 0, 0, 1, 2, 3};
    table.arrays.push_back({"T", 1, false,
                            {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}, {}});
    writeVtu(table, dir / "blowup.vtu");
    expectBitExact(table, readVtu(dir / "blowup.vtu"));
}

// Keeps every 3-vector's norm finite: see AsciiCannotHoldVectorsOfInfiniteNorm.
void limitVectors(std::vector<double>& values)
{
    for (double& v : values)
        if (std::abs(v) > 1e150) v = std::copysign(1e150, v);
}

TEST(Vtu, AsciiRoundTripIsBitExact)
{
    // VTK 9.1 writes ASCII doubles in shortest round-trip form (vtkNumberToString), so
    // ASCII files keep every value bit-exactly (denormals, 1e308, DBL_MAX included) except
    // the sign of zero: -0.0 is written "0". Binary files keep -0.0 too.
    ScratchDir dir;
    PointTable table = sampleTable(200);
    limitVectors(table.points);
    for (PointArray& array : table.arrays)
        if (array.components == 3) limitVectors(array.real);
    writeVtu(table, dir / "particles.vtu", false);
    const std::string text = readText(dir / "particles.vtu");
    EXPECT_NE(text.find("format=\"ascii\""), std::string::npos);
    EXPECT_EQ(text.find("AppendedData"), std::string::npos);
    const PointTable read = readVtu(dir / "particles.vtu");
    ASSERT_TRUE(std::signbit(table.find("T")->real[2]));
    EXPECT_FALSE(std::signbit(read.find("T")->real[2])) << "VTK now keeps -0.0 in ASCII: tighten this test";
    for (std::vector<double>* values : {&table.points, &table.arrays[3].real, &table.arrays[4].real})
        for (double& v : *values)
            if (v == 0.0) v = 0.0;  // -0.0 -> +0.0, as VTK's ASCII writer does
    expectBitExact(table, read);
}

TEST(Vtu, AsciiCannotHoldVectorsOfInfiniteNorm)
{
    // A VTK 9.1 limitation, not ours: its ASCII writer stores each 3-component array's norm
    // range as an <InformationKey> printed "inf" when a norm overflows, and its reader then
    // rejects the file. readVtu reports that as an Error; binary files have no such limit.
    ScratchDir dir;
    PointTable table;
    table.points = {0, 0, 0};
    table.arrays.push_back({"U", 3, false, {1e200, 1e200, 0}, {}});
    writeVtu(table, dir / "ascii.vtu", false);
    EXPECT_THROW(readVtu(dir / "ascii.vtu"), Error);
    writeVtu(table, dir / "binary.vtu");
    expectBitExact(table, readVtu(dir / "binary.vtu"));
}

TEST(Vtu, InlineBase64CannotHoldVectorsOfInfiniteNorm)
{
    // Inline base64 shares ASCII's limitation (VTK 9.1 writes the norm range as an inline
    // <InformationKey>), one reason the binary output is appended base64 instead.
    ScratchDir dir;
    PointTable table = sampleTable(200);
    writeVtu(table, dir / "infinite.vtu", VtuEncoding::inlineBase64);
    EXPECT_THROW(readVtu(dir / "infinite.vtu"), Error);
    limitVectors(table.points);
    for (PointArray& array : table.arrays)
        if (array.components == 3) limitVectors(array.real);
    writeVtu(table, dir / "finite.vtu", VtuEncoding::inlineBase64);
    expectBitExact(table, readVtu(dir / "finite.vtu"));
}

TEST(Vtu, BinaryFileIsAppendedCompressedWithTypedArrays)
{
    ScratchDir dir;
    writeVtu(sampleTable(10), dir / "particles.vtu");
    const std::string text = readText(dir / "particles.vtu");
    EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    EXPECT_NE(text.find("header_type=\"UInt64\""), std::string::npos);
    EXPECT_NE(text.find("<AppendedData encoding=\"base64\">"), std::string::npos);  // meshio misreads some raw ones
    EXPECT_NE(text.find("type=\"Int64\" Name=\"id\""), std::string::npos);
    EXPECT_NE(text.find("type=\"Int64\" Name=\"cellIndex\" NumberOfComponents=\"3\""), std::string::npos);
    EXPECT_NE(text.find("type=\"Float64\" Name=\"U\" NumberOfComponents=\"3\""), std::string::npos);
    EXPECT_NE(text.find("type=\"Float64\" Name=\"deltaT0\" NumberOfTuples=\"1\""), std::string::npos);
    EXPECT_NE(text.find("NumberOfPoints=\"10\""), std::string::npos);
    EXPECT_NE(text.find("NumberOfCells=\"10\""), std::string::npos);
    EXPECT_EQ(text.find("format=\"ascii\""), std::string::npos);
}

TEST(Vtu, EmptyAndArraylessTablesRoundTrip)
{
    ScratchDir dir;
    PointTable empty;
    empty.fieldData = {{"time", 0.0}};
    writeVtu(empty, dir / "empty.vtu");
    expectBitExact(empty, readVtu(dir / "empty.vtu"));

    PointTable pointsOnly;
    pointsOnly.points = {0.1, 0.2, 0.3};
    writeVtu(pointsOnly, dir / "points.vtu");
    expectBitExact(pointsOnly, readVtu(dir / "points.vtu"));
}

TEST(Vtu, MeshioReadsTheFile)
{
    ScratchDir dir;
    const PointTable table = sampleTable(123);
    const fs::path file = dir / "0.01" / "particles.vtu";
    writeVtu(table, file);
    const std::string script =
        "import sys, meshio, numpy as np\n"
        "m = meshio.read(sys.argv[1])\n"
        "assert len(m.points) == 123, len(m.points)\n"
        "assert set(m.point_data) == {'id', 'phase', 'cellIndex', 'T', 'U'}, m.point_data.keys()\n"
        "assert m.point_data['id'].dtype == np.int64 and m.point_data['id'][0] == 123 * 1000003\n"
        "assert m.point_data['U'].shape == (123, 3)\n"
        "assert m.point_data['T'][1] == 1.0 / 3.0 and m.points[0, 0] == 0.1\n"
        "assert [c.type for c in m.cells] == ['vertex'] and len(m.cells[0].data) == 123\n"
        "assert float(np.ravel(m.field_data['deltaT'])[0]) == 1.0 / 3.0, m.field_data\n";
    const fs::path scriptFile = dir / "check.py";
    std::ofstream(scriptFile) << script;
    const std::string command = "/usr/bin/python3 " + scriptFile.string() + " " + file.string();
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
}

TEST(Vtu, ReadsOtherNumericTypesByTheDocumentedRule)
{
    // Float32 widens to real, Int32/UInt8 become Int64 integers.
    ScratchDir dir;
    const fs::path file = dir / "foreign.vtu";
    std::ofstream(file) << R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">
  <UnstructuredGrid>
    <FieldData>
      <DataArray type="Int32" Name="timeIndex" NumberOfTuples="1" format="ascii">7</DataArray>
    </FieldData>
    <Piece NumberOfPoints="2" NumberOfCells="0">
      <PointData>
        <DataArray type="Float32" Name="T" format="ascii">0.5 -2.25</DataArray>
        <DataArray type="Int32" Name="phase" format="ascii">1 -3</DataArray>
        <DataArray type="UInt8" Name="mask" format="ascii">255 0</DataArray>
      </PointData>
      <Points>
        <DataArray type="Float32" NumberOfComponents="3" format="ascii">0 1 2 3 4 5</DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="ascii"></DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii"></DataArray>
        <DataArray type="UInt8" Name="types" format="ascii"></DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
)";
    const PointTable table = readVtu(file);
    EXPECT_EQ(table.points, (std::vector<double>{0, 1, 2, 3, 4, 5}));
    ASSERT_NE(table.find("T"), nullptr);
    EXPECT_FALSE(table.find("T")->integer);
    EXPECT_EQ(table.find("T")->real, (std::vector<double>{0.5, -2.25}));
    ASSERT_NE(table.find("phase"), nullptr);
    EXPECT_TRUE(table.find("phase")->integer);
    EXPECT_EQ(table.find("phase")->ints, (std::vector<std::int64_t>{1, -3}));
    ASSERT_NE(table.find("mask"), nullptr);
    EXPECT_EQ(table.find("mask")->ints, (std::vector<std::int64_t>{255, 0}));
    ASSERT_NE(table.findFieldData("timeIndex"), nullptr);
    EXPECT_EQ(*table.findFieldData("timeIndex"), 7.0);
}

TEST(Vtu, WriteLeavesNoTemporaryFiles)
{
    ScratchDir dir;
    writeVtu(sampleTable(50), dir / "particles.vtu");
    writeVtu(sampleTable(60), dir / "particles.vtu");  // overwrite
    EXPECT_EQ(directoryEntries(dir.path()), std::vector<std::string>{"particles.vtu"});
    EXPECT_EQ(readVtu(dir / "particles.vtu").size(), 60u);
}

TEST(Vtu, CreatesMissingDirectories)
{
    ScratchDir dir;
    const fs::path file = dir / "a" / "b" / "0.025" / "particles.vtu";
    writeVtu(sampleTable(5), file);
    EXPECT_EQ(readVtu(file).size(), 5u);
}

TEST(Vtu, UnwritableDirectoryThrowsNamingTheFile)
{
    ScratchDir dir;
    std::ofstream(dir / "notADirectory") << "x";
    const fs::path file = dir / "notADirectory" / "particles.vtu";
    try {
        writeVtu(sampleTable(5), file);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
}

TEST(Vtu, InconsistentTableIsRejected)
{
    ScratchDir dir;
    PointTable table = sampleTable(5);
    table.arrays[3].real.pop_back();
    EXPECT_THROW(writeVtu(table, dir / "bad.vtu"), Error);
    table = sampleTable(5);
    table.arrays.push_back(table.arrays[0]);  // duplicate name
    EXPECT_THROW(writeVtu(table, dir / "bad.vtu"), Error);
    EXPECT_FALSE(fs::exists(dir / "bad.vtu"));
    EXPECT_TRUE(directoryEntries(dir.path()).empty());
}

TEST(WriteAtomically, FailingWriterKeepsTheExistingFileAndLeavesNoTemporary)
{
    ScratchDir dir;
    const fs::path file = dir / "particles.vtu";
    std::ofstream(file) << "previous content";
    EXPECT_THROW(writeAtomically(file,
                                 [&file](const fs::path& tmp) {
                                     EXPECT_EQ(tmp.parent_path(), file.parent_path());
                                     std::ofstream(tmp) << "half a fi";
                                     throw Error("disk full");
                                 }),
                 Error);
    EXPECT_EQ(readText(file), "previous content");
    EXPECT_EQ(directoryEntries(dir.path()), std::vector<std::string>{"particles.vtu"});
}

TEST(WriteAtomically, WriterThatProducesNoFileThrows)
{
    ScratchDir dir;
    EXPECT_THROW(writeAtomically(dir / "x.txt", [](const fs::path&) {}), Error);
    EXPECT_TRUE(directoryEntries(dir.path()).empty());
}

TEST(WriteAtomically, ReplacesTheFile)
{
    ScratchDir dir;
    const fs::path file = dir / "sub" / "x.txt";
    writeAtomically(file, [](const fs::path& tmp) { std::ofstream(tmp) << "one"; });
    writeAtomically(file, [](const fs::path& tmp) { std::ofstream(tmp) << "two"; });
    EXPECT_EQ(readText(file), "two");
    EXPECT_EQ(directoryEntries(dir / "sub"), std::vector<std::string>{"x.txt"});
}

// A bad file must give one spherule::Error naming it, and VTK must print nothing.
void expectCleanReadError(const fs::path& file)
{
    ::testing::internal::CaptureStderr();
    ::testing::internal::CaptureStdout();
    std::string message;
    try {
        readVtu(file);
    } catch (const Error& e) {
        message = e.what();
    }
    const std::string err = ::testing::internal::GetCapturedStderr();
    const std::string out = ::testing::internal::GetCapturedStdout();
    EXPECT_NE(message, "") << "no spherule::Error for " << file;
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_EQ(err, "") << "VTK printed to stderr";
    EXPECT_EQ(out, "") << "VTK printed to stdout";
}

TEST(Vtu, MissingFileThrows)
{
    ScratchDir dir;
    expectCleanReadError(dir / "nothing.vtu");
}

TEST(Vtu, GarbageFileThrows)
{
    ScratchDir dir;
    std::ofstream(dir / "garbage.vtu") << "this is not a VTK file\n\x01\x02";
    expectCleanReadError(dir / "garbage.vtu");
    std::ofstream(dir / "empty.vtu");
    expectCleanReadError(dir / "empty.vtu");
}

TEST(Vtu, TruncatedFileThrows)
{
    ScratchDir dir;
    writeVtu(sampleTable(2000), dir / "full.vtu");
    const std::string text = readText(dir / "full.vtu");
    for (const double fraction : {0.1, 0.5, 0.9, 0.999}) {
        const fs::path file = dir / ("cut" + std::to_string(fraction) + ".vtu");
        std::ofstream(file, std::ios::binary) << text.substr(0, static_cast<std::size_t>(fraction * text.size()));
        expectCleanReadError(file);
    }
}

TEST(Vtu, CorruptCompressedDataThrows)
{
    ScratchDir dir;
    for (const VtuEncoding encoding : {VtuEncoding::appendedRaw, VtuEncoding::appendedBase64}) {
        writeVtu(sampleTable(2000), dir / "full.vtu", encoding);
        std::string text = readText(dir / "full.vtu");
        const std::size_t data = text.find("<AppendedData encoding=");
        ASSERT_NE(data, std::string::npos);
        // Overwrite the middle of the compressed blocks: zlib must detect it.
        const std::size_t start = data + (text.size() - data) / 2;
        for (std::size_t i = start; i < start + 64; ++i) text[i] = static_cast<char>(text[i] ^ 0x5a);
        std::ofstream(dir / "corrupt.vtu", std::ios::binary) << text;
        expectCleanReadError(dir / "corrupt.vtu");
    }
}

// Each of these once crashed VTK 9.1's reader (null array, division by zero) or made it
// print; readVtu checks the header and block sizes first.
TEST(Vtu, CorruptHeadersThrow)
{
    ScratchDir dir;
    writeVtu(sampleTable(300), dir / "full.vtu", VtuEncoding::appendedRaw);
    const std::string good = readText(dir / "full.vtu");
    auto corrupted = [&](const std::string& name, const std::string& from, const std::string& to) {
        std::string text = good;
        const std::size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) text.replace(at, from.size(), to);
        std::ofstream(dir / name, std::ios::binary) << text;
        return dir / name;
    };
    expectCleanReadError(corrupted("type.vtu", "type=\"Float64\" Name=\"time\"", "tZpe=\"Float64\" Name=\"time\""));
    expectCleanReadError(corrupted("format.vtu", "format=\"appended\"", "format=\"appendez\""));
    expectCleanReadError(corrupted("components.vtu", "Name=\"Points\" NumberOfComponents=\"3\"", "Name=\"Points\""));
    expectCleanReadError(corrupted("count.vtu", "NumberOfPoints=\"300\"", "NumberOfPoints=\"300000000000\""));
    expectCleanReadError(corrupted("headerType.vtu", "header_type=\"UInt64\"", "h0ader_type=\"UInt64\""));
    expectCleanReadError(corrupted("unstructured.vtu", "type=\"UnstructuredGrid\"", "type=\"PolyData\""));

    // Zero block size in the first array's compression header: nblocks, blockSize, ...
    std::string text = good;
    const std::size_t data = text.find('_', text.find("<AppendedData")) + 1;
    for (std::size_t i = data + 8; i < data + 16; ++i) text[i] = '\0';
    std::ofstream(dir / "blockSize.vtu", std::ios::binary) << text;
    expectCleanReadError(dir / "blockSize.vtu");

    // The same in base64: its first 32 characters are the words 1, 0, 0 (one block of size 0).
    writeVtu(sampleTable(300), dir / "base64.vtu", VtuEncoding::appendedBase64);
    text = readText(dir / "base64.vtu");
    text.replace(text.find('_', text.find("<AppendedData")) + 1, 32, "AQAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA");
    std::ofstream(dir / "blockSize64.vtu", std::ios::binary) << text;
    expectCleanReadError(dir / "blockSize64.vtu");
}

// VTK 9.1 reads NumberOfPoints tuples and ignores the rest: an edited count (binary or
// ASCII, smaller or larger) is an error naming NumberOfPoints, not a run with fewer particles.
TEST(Vtu, EditedNumberOfPointsThrows)
{
    ScratchDir dir;
    for (const bool binary : {true, false}) {
        writeVtu(sampleTable(300), dir / "full.vtu", binary);
        const std::string good = readText(dir / "full.vtu");
        for (const char* count : {"290", "310", "0"}) {
            std::string text = good;
            const std::string from = "NumberOfPoints=\"300\"";
            text.replace(text.find(from), from.size(), std::string("NumberOfPoints=\"") + count + "\"");
            std::ofstream(dir / "edited.vtu", std::ios::binary) << text;
            expectCleanReadError(dir / "edited.vtu");
            try {
                readVtu(dir / "edited.vtu");
            } catch (const Error& e) {
                EXPECT_EQ(e.entry(), "NumberOfPoints") << (binary ? "binary " : "ascii ") << count << ": " << e.what();
            }
        }
    }
}

TEST(Vtu, RandomByteFlipsNeverCrashOrPrint)
{
    ScratchDir dir;
    for (const VtuEncoding encoding : {VtuEncoding::appendedBase64, VtuEncoding::appendedRaw}) {
        writeVtu(sampleTable(500), dir / "full.vtu", encoding);
        const std::string good = readText(dir / "full.vtu");
        std::mt19937_64 random(11);
        int rejected = 0;
        ::testing::internal::CaptureStderr();
        for (int trial = 0; trial < 300; ++trial) {
            std::string text = good;
            for (int flip = 0; flip < 3; ++flip) text[random() % text.size()] = static_cast<char>(random());
            std::ofstream(dir / "flipped.vtu", std::ios::binary) << text;
            try {
                readVtu(dir / "flipped.vtu");
            } catch (const Error&) {
                ++rejected;
            }
        }
        EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
        EXPECT_GT(rejected, 250);  // almost every flip lands in compressed data or the header
    }
}

}  // namespace
}  // namespace spherule

// A full disk reads "no space left on device" whichever way VTK reports it (its own code, the
// errno it stores as its code, or only errno); without any of them, VTK's message.
TEST(WriteFailure, FullDiskIsNamed)
{
    // vtkErrorCode's values (VTK is private to spherule_io; WriteFailure.cpp asserts them).
    constexpr unsigned long OutOfDiskSpaceError = 20007, UnknownError = 20008;
    EXPECT_EQ(spherule::vtkWriteFailure(OutOfDiskSpaceError, "", 0), "no space left on device");
    EXPECT_EQ(spherule::vtkWriteFailure(ENOSPC, "", 0), "no space left on device");
    EXPECT_EQ(spherule::vtkWriteFailure(UnknownError, "", ENOSPC), "no space left on device");
    EXPECT_EQ(spherule::vtkWriteFailure(EACCES, "", 0), "permission denied");
    EXPECT_EQ(spherule::vtkWriteFailure(UnknownError, "Error opening output file", 0),
              "Error opening output file");
    EXPECT_EQ(spherule::vtkWriteFailure(0, "", 0), "unknown VTK error");
    EXPECT_EQ(spherule::systemErrorText(ENOSPC), "no space left on device");
}
