#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "core/Error.hpp"
#include "physics/StateIO.hpp"

namespace spherule {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Four 2D particles in the unit square as spheruleParticles writes them (time 0).
PointTable validTable()
{
    PointTable t;
    for (int i = 0; i < 4; ++i) t.points.insert(t.points.end(), {0.25 + 0.5 * (i % 2), 0.25 + 0.5 * (i / 2), 0.0});
    t.arrays.push_back({"id", 1, true, {}, {0, 1, 2, 3}});
    t.arrays.push_back({"m", 1, false, {0.25, 0.25, 0.25, 0.25}, {}});
    t.arrays.push_back({"rho", 1, false, {1, 1, 1, 1}, {}});
    t.arrays.push_back({"h", 1, false, {0.5, 0.5, 0.5, 0.5}, {}});
    t.arrays.push_back({"T", 1, false, {300, 300, 300, 300}, {}});
    t.arrays.push_back({"phase", 1, true, {}, {0, 1, 0, 1}});
    t.arrays.push_back({"U", 3, false, std::vector<double>(12, 0.0), {}});
    t.fieldData = {{"time", 0}, {"timeIndex", 0}, {"deltaT", 0}, {"deltaT0", 0}, {"spacing", 0.5}, {"dimension", 2}};
    return t;
}

PointArray& arrayOf(PointTable& t, const std::string& name)
{
    for (PointArray& a : t.arrays)
        if (a.name == name) return a;
    throw std::logic_error("no array " + name);
}

void setFieldData(PointTable& t, const std::string& name, double value)
{
    for (auto& [key, v] : t.fieldData)
        if (key == name) v = value;
}

void eraseFieldData(PointTable& t, const std::string& name)
{
    std::erase_if(t.fieldData, [&](const auto& entry) { return entry.first == name; });
}

// The entry of the error checkParticleFile throws for `t` read from directory `timeName`
// ("" when it accepts the file); the error must name the file.
std::string rejectedEntry(const PointTable& t, const std::string& timeName = "0", const DomainSettings& domain = {})
{
    const std::string name = timeName + "/particles.vtu";
    try {
        checkParticleFile(t, name, timeName, 2, domain);
    } catch (const Error& e) {
        EXPECT_EQ(e.where().file, name);
        return e.entry();
    }
    return "";
}

TEST(ParticleFile, AcceptsAValidFile) { EXPECT_EQ(rejectedEntry(validTable()), ""); }

TEST(ParticleFile, NoParticlesIsAnError)
{
    PointTable t = validTable();
    t.points.clear();
    for (PointArray& a : t.arrays) a.real.clear(), a.ints.clear();
    EXPECT_EQ(rejectedEntry(t), "NumberOfPoints");
}

TEST(ParticleFile, RequiredArraysPresent)
{
    for (const char* field : {"id", "m", "rho", "h"}) {
        PointTable t = validTable();
        std::erase_if(t.arrays, [&](const PointArray& a) { return a.name == field; });
        EXPECT_EQ(rejectedEntry(t), field);
    }
}

TEST(ParticleFile, RangesOfThePointFields)
{
    auto withValue = [](const char* field, double value) {
        PointTable t = validTable();
        arrayOf(t, field).real[2] = value;
        return t;
    };
    for (const char* field : {"m", "rho", "h", "T"}) {
        EXPECT_EQ(rejectedEntry(withValue(field, 0)), field);
        EXPECT_EQ(rejectedEntry(withValue(field, -1)), field);
        EXPECT_EQ(rejectedEntry(withValue(field, nan)), field);
    }
    PointTable velocity = validTable();
    arrayOf(velocity, "U").real[4] = std::numeric_limits<double>::infinity();
    EXPECT_EQ(rejectedEntry(velocity), "U");
    PointTable position = validTable();
    position.points[1] = nan;
    EXPECT_EQ(rejectedEntry(position), "Points");
    for (std::int64_t code : {-1, 2, 7}) {
        PointTable t = validTable();
        arrayOf(t, "phase").ints[1] = code;
        EXPECT_EQ(rejectedEntry(t), "phase");
    }
}

TEST(ParticleFile, IdsAreUnique)
{
    PointTable t = validTable();
    arrayOf(t, "id").ints[3] = 1;
    EXPECT_EQ(rejectedEntry(t), "id");
}

TEST(ParticleFile, RequiredFieldData)
{
    for (const char* entry : {"time", "timeIndex", "deltaT", "deltaT0", "spacing"}) {
        PointTable t = validTable();
        eraseFieldData(t, entry);
        EXPECT_EQ(rejectedEntry(t), entry);
    }
    PointTable t = validTable();
    setFieldData(t, "dimension", 3);
    EXPECT_EQ(rejectedEntry(t), "dimension");
    PointTable restart = validTable();  // after the first step deltaT is the step taken
    setFieldData(restart, "timeIndex", 5);
    EXPECT_EQ(rejectedEntry(restart), "deltaT");
    setFieldData(restart, "timeIndex", 2.5);
    EXPECT_EQ(rejectedEntry(restart), "timeIndex");
}

TEST(ParticleFile, TimeAgreesWithItsDirectoryToTheNamesDigits)
{
    auto at = [](double time) {
        PointTable t = validTable();
        setFieldData(t, "time", time);
        setFieldData(t, "timeIndex", 5);
        setFieldData(t, "deltaT", 0.01);
        return t;
    };
    EXPECT_EQ(rejectedEntry(at(0.0525), "0.0525"), "");
    EXPECT_EQ(rejectedEntry(at(0.05251), "0.0525"), "");  // timePrecision 3 named it so
    EXPECT_EQ(rejectedEntry(at(1e-5), "1e-05"), "");
    EXPECT_EQ(rejectedEntry(at(123), "0.0525"), "time");
    EXPECT_EQ(rejectedEntry(at(0.053), "0.0525"), "time");
    EXPECT_EQ(rejectedEntry(at(0.3), "0"), "time");
}

TEST(ParticleFile, ParticlesInsideTheDomainBox)
{
    DomainSettings domain;
    domain.min = std::array<double, 3>{0, 0, 0};
    domain.max = std::array<double, 3>{1, 1, 0};
    EXPECT_EQ(rejectedEntry(validTable(), "0", domain), "");
    PointTable t = validTable();
    t.points[3 * 2 + 1] = 1.5;
    EXPECT_EQ(rejectedEntry(t, "0", domain), "Points");
    domain.periodic[1] = true;  // as the flow's escape check: periodic axes wrap
    EXPECT_EQ(rejectedEntry(t, "0", domain), "");
}

}  // namespace
}  // namespace spherule
