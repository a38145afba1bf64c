#pragma once
// type box: min (x y z); max (x y z): the closed box [min, max] (a rectangle in 2D).
#include "geometry/Region.hpp"

namespace spherule {

template <int Dim>
class BoxRegion final : public Region<Dim> {
public:
    static constexpr const char* typeName = "box";
    static std::vector<std::string> keywords() { return {"min", "max"}; }
    // max must exceed min on each of the Dim axes.
    explicit BoxRegion(const Dictionary& dict);

    bool contains(const Eigen::Vector3d& x) const override;
    BoundingBox bounds() const override { return {min_, max_}; }

private:
    Eigen::Vector3d min_, max_;
};

extern template class BoxRegion<2>;
extern template class BoxRegion<3>;

}  // namespace spherule
