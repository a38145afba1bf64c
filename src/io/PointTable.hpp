#pragma once
// A dimension-free table of points and named point arrays: what a .vtu file holds.
// ParticleSet<Dim> converts to and from it, so io needs no particle or Dim knowledge.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace spherule {

struct PointArray {
    std::string name;
    int components = 1;                // 1 (scalar) or 3 (vector, z = 0 in 2D)
    bool integer = false;              // Int64 (ids, phase) instead of Float64
    std::vector<double> real;          // size = points * components when !integer
    std::vector<std::int64_t> ints;    // size = points * components when integer
};

struct PointTable {
    std::vector<double> points;  // x y z per point (z = 0 in 2D)
    std::vector<PointArray> arrays;
    std::vector<std::pair<std::string, double>> fieldData;  // time, timeIndex, deltaT, deltaT0, ...

    std::size_t size() const { return points.size() / 3; }
    const PointArray* find(const std::string& name) const;
    const double* findFieldData(const std::string& name) const;
};

}  // namespace spherule
