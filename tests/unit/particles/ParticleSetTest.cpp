#include <gtest/gtest.h>

#include "core/Error.hpp"
#include "particles/ParticleSet.hpp"

using namespace spherule;

namespace {
ParticleSet<2> makeSet()
{
    ParticleSet<2> p;
    const auto T = p.addScalar("T", 300.0);
    const auto U = p.addVector("U");
    const auto phase = p.addInt("phase", 1);
    p.resize(4);
    for (int i = 0; i < 4; ++i) {
        p.positions()[i] = Vec<2>(i, 10 + i);
        p.ids()[i] = 100 + i;
        p[T][i] = 300 + i;
        p[U][i] = Vec<2>(-i, 2 * i);
        p[phase][i] = i % 2;
    }
    return p;
}
}  // namespace

TEST(ParticleSet, FieldsTakeTheirInitialValueOnResize)
{
    ParticleSet<3> p;
    const auto T = p.addScalar("T", 7.5);
    p.resize(3);
    const auto C = p.addScalar("C", 2.0);  // registered after the resize: sized at once
    EXPECT_EQ(p[T], std::vector<double>(3, 7.5));
    EXPECT_EQ(p[C], std::vector<double>(3, 2.0));
    EXPECT_EQ(p.addScalar("T").slot, T.slot);  // the same name is the same field
    EXPECT_FALSE(p.findVector("T").has_value());
}

TEST(ParticleSet, ReorderPermutesEveryField)
{
    ParticleSet<2> p = makeSet();
    p.reorder({2, 0, 3, 1});
    const auto T = *p.findScalar("T");
    const auto U = *p.findVector("U");
    const auto phase = *p.findInt("phase");
    const std::vector<Index> expectedIds{102, 100, 103, 101};
    EXPECT_EQ(p.ids(), expectedIds);
    EXPECT_EQ(p[T], (std::vector<double>{302, 300, 303, 301}));
    EXPECT_EQ(p[U][0], Vec<2>(-2, 4));
    EXPECT_EQ(p.positions()[3], Vec<2>(1, 11));
    EXPECT_EQ(p[phase], (std::vector<std::int64_t>{0, 0, 1, 1}));
    EXPECT_THROW(p.reorder({0, 1}), Error);
}

TEST(ParticleSet, TableRoundTripIsExact)
{
    const ParticleSet<2> p = makeSet();
    const PointTable t = p.toTable();
    ASSERT_EQ(t.size(), 4u);
    EXPECT_EQ(t.points[3 * 2 + 2], 0.0);  // z = 0 in 2D
    ASSERT_NE(t.find("U"), nullptr);
    EXPECT_EQ(t.find("U")->components, 3);
    EXPECT_TRUE(t.find("id")->integer);

    ParticleSet<2> q;
    q.addScalar("T");
    q.fromTable(t, "test.vtu");
    EXPECT_EQ(q.ids(), p.ids());
    EXPECT_EQ(q.positions(), p.positions());
    EXPECT_EQ(q[*q.findScalar("T")], p[*p.findScalar("T")]);
    EXPECT_EQ(q[*q.findVector("U")], p[*p.findVector("U")]);
}

TEST(ParticleSet, FromTableNamesAMissingField)
{
    PointTable t = makeSet().toTable();
    ParticleSet<2> q;
    q.addScalar("p");  // registered, so required on restart
    try {
        q.fromTable(t, "0.5/particles.vtu");
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("0.5/particles.vtu"), std::string::npos);
        EXPECT_EQ(e.entry(), "p");
    }
}

TEST(ParticleSet, UnwrittenFieldsStayOutOfTheTable)
{
    ParticleSet<3> p;
    p.addScalar("scratch", 0.0, false);
    p.resize(2);
    EXPECT_EQ(p.toTable().find("scratch"), nullptr);
}
