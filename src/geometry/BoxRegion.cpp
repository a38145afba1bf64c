#include "geometry/BoxRegion.hpp"

#include "io/Dictionary.hpp"

namespace spherule {

template <int Dim>
BoxRegion<Dim>::BoxRegion(const Dictionary& dict)
    : min_(toVector3(dict.getVector("min", dim::length))), max_(toVector3(dict.getVector("max", dim::length)))
{
    for (int d = 0; d < Dim; ++d)
        if (!(max_[d] > min_[d])) throw dict.error("max", "the box is empty (max <= min on an axis)");
}

template <int Dim>
bool BoxRegion<Dim>::contains(const Eigen::Vector3d& x) const
{
    for (int d = 0; d < Dim; ++d)
        if (x[d] < min_[d] || x[d] > max_[d]) return false;
    return true;
}

template class BoxRegion<2>;
template class BoxRegion<3>;

}  // namespace spherule
