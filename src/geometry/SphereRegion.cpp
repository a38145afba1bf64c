#include "geometry/SphereRegion.hpp"

#include "io/Dictionary.hpp"

namespace spherule {

template <int Dim>
SphereRegion<Dim>::SphereRegion(const Dictionary& dict)
    : centre_(toVector3(dict.getVector("centre", dim::length))), radius_(dict.getScalar("radius", dim::length))
{
    if (!(radius_ > 0)) throw dict.error("radius", "must be positive");
}

template <int Dim>
bool SphereRegion<Dim>::contains(const Eigen::Vector3d& x) const
{
    return (x - centre_).head(Dim).squaredNorm() <= radius_ * radius_;
}

template <int Dim>
BoundingBox SphereRegion<Dim>::bounds() const
{
    return {centre_.array() - radius_, centre_.array() + radius_};
}

template class SphereRegion<2>;
template class SphereRegion<3>;

}  // namespace spherule
