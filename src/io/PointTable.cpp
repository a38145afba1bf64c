#include "io/PointTable.hpp"

namespace spherule {

const PointArray* PointTable::find(const std::string& name) const
{
    for (const PointArray& array : arrays)
        if (array.name == name) return &array;
    return nullptr;
}

const double* PointTable::findFieldData(const std::string& name) const
{
    for (const auto& [key, value] : fieldData)
        if (key == name) return &value;
    return nullptr;
}

}  // namespace spherule
