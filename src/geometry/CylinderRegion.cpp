#include "geometry/CylinderRegion.hpp"

#include "io/Dictionary.hpp"

namespace spherule {

template <int Dim>
CylinderRegion<Dim>::CylinderRegion(const Dictionary& dict)
    : p1_(toVector3(dict.getVector("p1", dim::length))),
      p2_(toVector3(dict.getVector("p2", dim::length))),
      radius_(dict.getScalar("radius", dim::length))
{
    if (!(radius_ > 0)) throw dict.error("radius", "must be positive");
    Eigen::Vector3d axis = p2_ - p1_;
    if (Dim == 2) axis[2] = 0;
    if (axis.norm() == 0) throw dict.error("p2", "p1 and p2 coincide");
}

template <int Dim>
bool CylinderRegion<Dim>::contains(const Eigen::Vector3d& x) const
{
    const Eigen::Vector3d axis = (p2_ - p1_);
    const Eigen::Vector3d rel = x - p1_;
    Eigen::Vector3d axisD = axis, relD = rel;
    if (Dim == 2) axisD[2] = relD[2] = 0;
    const double t = relD.dot(axisD) / axisD.squaredNorm();
    if (t < 0 || t > 1) return false;
    return (relD - t * axisD).squaredNorm() <= radius_ * radius_;
}

template <int Dim>
BoundingBox CylinderRegion<Dim>::bounds() const
{
    return {p1_.cwiseMin(p2_).array() - radius_, p1_.cwiseMax(p2_).array() + radius_};
}

template class CylinderRegion<2>;
template class CylinderRegion<3>;

}  // namespace spherule
