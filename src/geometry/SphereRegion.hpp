#pragma once
// type sphere: centre (x y z); radius r: the closed ball |x - centre| <= r (a disc in 2D).
#include "geometry/Region.hpp"

namespace spherule {

template <int Dim>
class SphereRegion final : public Region<Dim> {
public:
    static constexpr const char* typeName = "sphere";
    static std::vector<std::string> keywords() { return {"centre", "radius"}; }
    // radius must be positive.
    explicit SphereRegion(const Dictionary& dict);

    bool contains(const Eigen::Vector3d& x) const override;
    BoundingBox bounds() const override;

private:
    Eigen::Vector3d centre_;
    double radius_ = 0;
};

extern template class SphereRegion<2>;
extern template class SphereRegion<3>;

}  // namespace spherule
