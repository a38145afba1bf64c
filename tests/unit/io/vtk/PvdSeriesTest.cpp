#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/Error.hpp"
#include "io/VtkIO.hpp"
#include "ScratchDir.hpp"

namespace spherule {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;
using Entries = std::vector<std::pair<double, std::string>>;

std::string readText(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(PvdSeries, WritesSortedCollection)
{
    ScratchDir dir;
    PvdSeries series(dir / "myCase.pvd");
    series.add(0.01, "0.01/particles.vtu");
    series.add(0, "0/particles.vtu");
    series.add(0.025, "0.025/particles.vtu");
    series.write();
    EXPECT_EQ(readText(dir / "myCase.pvd"),
              "<?xml version=\"1.0\"?>\n"
              "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
              "  <Collection>\n"
              "    <DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"0/particles.vtu\"/>\n"
              "    <DataSet timestep=\"0.01\" group=\"\" part=\"0\" file=\"0.01/particles.vtu\"/>\n"
              "    <DataSet timestep=\"0.025\" group=\"\" part=\"0\" file=\"0.025/particles.vtu\"/>\n"
              "  </Collection>\n"
              "</VTKFile>\n");
}

TEST(PvdSeries, AddReplacesAnEqualTimeAndRemoveDropsIt)
{
    ScratchDir dir;
    PvdSeries series(dir / "c.pvd");
    series.add(0.5, "old.vtu");
    series.add(0.2, "a.vtu");
    series.add(0.5, "new.vtu");
    EXPECT_EQ(series.entries(), (Entries{{0.2, "a.vtu"}, {0.5, "new.vtu"}}));
    series.remove(0.2);
    series.remove(0.3);  // absent: no effect
    EXPECT_EQ(series.entries(), (Entries{{0.5, "new.vtu"}}));
}

TEST(PvdSeries, LoadRoundTripsTimesExactlyAndDropsLaterOnes)
{
    ScratchDir dir;
    const double third = 1.0 / 3.0;
    const double awkward = 0.1 + 0.2;  // 0.30000000000000004
    {
        PvdSeries series(dir / "c.pvd");
        for (const double t : {0.0, 0.1, awkward, third, 1e-7, 2.5})
            series.add(t, std::string("t").append(std::to_string(t)).append("/particles & <more>.vtu"));
        series.write();
    }
    PvdSeries restarted(dir / "c.pvd");
    restarted.load(third);
    const Entries expected{{0.0, "t0.000000/particles & <more>.vtu"},
                           {1e-7, "t0.000000/particles & <more>.vtu"},
                           {0.1, "t0.100000/particles & <more>.vtu"},
                           {awkward, "t0.300000/particles & <more>.vtu"},
                           {third, "t0.333333/particles & <more>.vtu"}};
    EXPECT_EQ(restarted.entries(), expected);

    restarted.load(1e9);
    EXPECT_EQ(restarted.entries().size(), 6u);
    EXPECT_EQ(restarted.entries().back().first, 2.5);
}

TEST(PvdSeries, MissingFileLoadsEmpty)
{
    ScratchDir dir;
    PvdSeries series(dir / "none.pvd");
    series.add(1, "x.vtu");
    series.load(10);
    EXPECT_TRUE(series.entries().empty());
}

TEST(PvdSeries, ReadsParaViewStyleFile)
{
    ScratchDir dir;
    std::ofstream(dir / "pv.pvd") << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
                                     "<Collection>\n<DataSet timestep=\"2\" file=\"b.vtu\"/>"
                                     "<DataSet timestep=\"1e-3\" part=\"0\" file=\"a.vtu\"/>\n"
                                     "</Collection>\n</VTKFile>\n";
    PvdSeries series(dir / "pv.pvd");
    series.load(100);
    EXPECT_EQ(series.entries(), (Entries{{1e-3, "a.vtu"}, {2, "b.vtu"}}));
}

TEST(PvdSeries, MalformedFileThrowsNamingIt)
{
    ScratchDir dir;
    const std::vector<std::string> bad = {
        "not xml at all",
        "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"1\" file=\"a.vtu\"/>",  // unterminated
        "<VTKFile type=\"UnstructuredGrid\"><Collection/></VTKFile>",
        "<VTKFile type=\"Collection\"></VTKFile>",
        "<VTKFile type=\"Collection\"><Collection><DataSet file=\"a.vtu\"/></Collection></VTKFile>",
        "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"1\"/></Collection></VTKFile>",
        "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"0.1x\" file=\"a\"/></Collection></VTKFile>",
        "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"nan\" file=\"a\"/></Collection></VTKFile>",
    };
    for (std::size_t i = 0; i < bad.size(); ++i) {
        const fs::path file = dir / ("bad" + std::to_string(i) + ".pvd");
        std::ofstream(file) << bad[i];
        PvdSeries series(file);
        ::testing::internal::CaptureStderr();
        std::string message;
        try {
            series.load(10);
        } catch (const Error& e) {
            message = e.what();
        }
        EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << bad[i];
        EXPECT_NE(message.find(file.string()), std::string::npos) << bad[i] << " gave '" << message << "'";
    }
}

TEST(PvdSeries, WriteIsAtomicAndRewritesWholeFile)
{
    ScratchDir dir;
    PvdSeries series(dir / "c.pvd");
    series.add(0, "0/particles.vtu");
    series.write();
    series.add(1, "1/particles.vtu");
    series.write();
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir.path())) names.push_back(entry.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{"c.pvd"});
    PvdSeries reread(dir / "c.pvd");
    reread.load(10);
    EXPECT_EQ(reread.entries(), (Entries{{0, "0/particles.vtu"}, {1, "1/particles.vtu"}}));
}

}  // namespace
}  // namespace spherule
