#pragma once
// type cylinder: p1 (x y z); p2 (x y z); radius r: the closed cylinder of axis p1 -> p2
// (in 2D the rectangle of the axis projected on the plane, half-width r).
#include "geometry/Region.hpp"

namespace spherule {

template <int Dim>
class CylinderRegion final : public Region<Dim> {
public:
    static constexpr const char* typeName = "cylinder";
    static std::vector<std::string> keywords() { return {"p1", "p2", "radius"}; }
    // radius must be positive and p1, p2 distinct (in the plane, in 2D).
    explicit CylinderRegion(const Dictionary& dict);

    bool contains(const Eigen::Vector3d& x) const override;
    BoundingBox bounds() const override;

private:
    Eigen::Vector3d p1_, p2_;
    double radius_ = 0;
};

extern template class CylinderRegion<2>;
extern template class CylinderRegion<3>;

}  // namespace spherule
